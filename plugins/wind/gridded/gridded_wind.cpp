#include "gridded_wind.hpp"

#include <stdexcept>

#include "vertisim/sdk/params.hpp"
#include "vertisim/sdk/utc_time.hpp"
#include "wind_csv.hpp"
#include "wind_time.hpp"

namespace vertisim::plugins {

GriddedWind::GriddedWind(windfield::WindField field, double time_origin_unix_s)
    : field_(std::move(field)), origin_(time_origin_unix_s) {}

sdk::ParamSpecList GriddedWind::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"file", K::string, "", "", "required", "the wind CSV; relative to the scenario file"},
      {"interpolation", K::choice, "", "linear", "linear, nearest", "in space and time"},
      {"neighbors", K::integer, "", "4", "[1, 16]", "grid points used around a query"},
      {"time_origin", K::choice, "", "scenario", "scenario, data",
       "time 0 of the data: the scenario start or the first record"},
      {"outside_time", K::choice, "", "clamp", "clamp, error, wrap",
       "a query outside the data's period"},
  };
  return sdk::param_list(specs);
}

void GriddedWind::configure(const sdk::PluginContext& context) {
  const sdk::Params& p = context.params;
  const std::string file =
      windfield::resolve_data_path(p.require_string("file"), context.scenario.source_file);
  const std::string interpolation = p.choice("interpolation", {"linear", "nearest"}, "linear");
  const int neighbors = static_cast<int>(p.integer("neighbors", 4, {1, 16}));
  const std::string origin = p.choice("time_origin", {"scenario", "data"}, "scenario");
  const std::string outside = p.choice("outside_time", {"clamp", "error", "wrap"}, "clamp");

  windfield::WindField f;
  try {
    f = windfield::read_wind_csv(file);
  } catch (const sdk::ParamError&) {
    throw;                             // located in the wind file
  } catch (const std::exception& e) {  // cannot open it, or a field it cannot hold
    p.fail("file", e.what());
  }
  f.set_interpolation(interpolation == "nearest" ? windfield::Interpolation::nearest
                                                 : windfield::Interpolation::linear);
  f.set_neighbors(neighbors);
  f.set_time_outside(outside == "error"  ? windfield::TimeOutside::error
                     : outside == "wrap" ? windfield::TimeOutside::wrap
                                         : windfield::TimeOutside::clamp);
  origin_ =
      origin == "data" ? f.times().front() : static_cast<double>(context.scenario.start_unix_s);
  field_ = std::move(f);
  if (context.log.enabled(sdk::LogLevel::info)) {
    context.log.info("wind.gridded: " + file + ": " + std::to_string(field_.records()) +
                     " records (" + sdk::format_utc_time(field_.times().front()) + " .. " +
                     sdk::format_utc_time(field_.times().back()) + ") x " +
                     std::to_string(field_.locations()) +
                     (field_.is_rectilinear() ? " grid points" : " scattered points") + " x " +
                     std::to_string(field_.levels()) + " levels");
  }
}

sdk::WindVector GriddedWind::wind(const sdk::WindQuery& q) const {
  return field_.sample(q.position, q.altitude_m, origin_ + q.time_s);
}

}  // namespace vertisim::plugins
