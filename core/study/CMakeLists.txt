# The wind-resilience study's own parts (docs/study.md): the study file, the flight table cache,
# day clustering on Eigen, what the evaluation counts (resilience), the study database and
# report. The pipeline that runs them with the plugins and the planner processes is
# `vertisim study` (core/app/study_command.cpp).
add_library(vertisim_study STATIC
  day_clustering.cpp
  flight_days.cpp
  resilience.cpp
  study_database.cpp
  study_spec.cpp)
target_include_directories(vertisim_study PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_study
  PUBLIC vertisim_config vertisim_sdk Eigen3::Eigen
  PRIVATE vertisim_geo vertisim_storage)
