#pragma once
// Wind views the study flies in. The study's wind plugin is configured once, with the wind
// period's start as its time 0; a validation run of a later day flies in that wind through a
// time-shifted view, so a day's run meets exactly the winds of its flight-table rows (and a
// multi-year synthetic field is generated once, not once per run).

#include "vertisim/sdk/wind_model.hpp"

namespace vertisim::study {

class TimeShiftedWind final : public sdk::WindModel {
 public:
  // Query time t is the inner model's time t + offset_s. `inner` must outlive this view.
  TimeShiftedWind(const sdk::WindModel& inner, double offset_s)
      : inner_(inner), offset_s_(offset_s) {}
  sdk::WindVector wind(const sdk::WindQuery& q) const override {
    return inner_.wind(sdk::WindQuery{q.position, q.altitude_m, q.time_s + offset_s_});
  }

 private:
  const sdk::WindModel& inner_;
  double offset_s_;
};

// Still air: the reference of "more energy in headwinds".
class StillAir final : public sdk::WindModel {
 public:
  sdk::WindVector wind(const sdk::WindQuery&) const override { return {0.0, 0.0}; }
};

}  // namespace vertisim::study
