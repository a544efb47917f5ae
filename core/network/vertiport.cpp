#include "network/vertiport.hpp"

#include <cmath>
#include <stdexcept>

namespace vertisim::network {

const std::vector<LayoutPreset>& layout_presets() {
  static const std::vector<LayoutPreset> presets = {
      {"single_fato", 1, VertiportLayout{30.0, 30.0, 30.0}},
      {"two_fato", 2, VertiportLayout{30.0, 45.0, 45.0}},
  };
  return presets;
}

std::optional<LayoutPreset> find_layout_preset(std::string_view name) {
  for (const auto& p : layout_presets()) {
    if (p.name == name) return p;
  }
  return std::nullopt;
}

void apply_layout_preset(std::string_view name, sdk::VertiportInfo& info, VertiportLayout& layout) {
  const auto preset = find_layout_preset(name);
  if (!preset) {
    std::string known;
    for (const auto& p : layout_presets())
      known += (known.empty() ? "" : ", ") + std::string(p.name);
    throw std::invalid_argument("unknown vertiport layout preset '" + std::string(name) +
                                "' (known: " + known + ")");
  }
  info.fato_pads = preset->fato_pads;
  layout = preset->layout;
}

namespace {

void check_time(const std::string& vertiport, const char* what, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument("vertiport " + vertiport + ": " + what +
                                " must be a finite time >= 0, got " + std::to_string(value));
  }
}

}  // namespace

Vertiport::Vertiport(kernel::Simulator& sim, const sdk::VertiportInfo& info,
                     const VertiportLayout& l, bool arrivals_first)
    : layout(l) {
  if (info.fato_pads < 1) {
    throw std::invalid_argument("vertiport " + info.id + ": needs at least one FATO, got " +
                                std::to_string(info.fato_pads));
  }
  if (info.parking_pads < 0 || info.chargers < 0) {
    throw std::invalid_argument("vertiport " + info.id + ": negative parking pad or charger count");
  }
  if (info.chargers > info.parking_pads) {
    throw std::invalid_argument("vertiport " + info.id + ": " + std::to_string(info.chargers) +
                                " chargers but only " + std::to_string(info.parking_pads) +
                                " parking pads (a charger belongs to a pad)");
  }
  check_time(info.id, "fato_separation", layout.fato_separation_s);
  check_time(info.id, "taxi_out", layout.taxi_out_s);
  check_time(info.id, "taxi_in", layout.taxi_in_s);
  fato = std::make_unique<kernel::Resource>(sim, info.id + ".fato", info.fato_pads,
                                            kernel::QueueDiscipline::priority);
  if (!arrivals_first) fato_priority_departure = fato_priority_arrival;
  if (info.parking_pads > 0)
    pads = std::make_unique<kernel::Resource>(sim, info.id + ".pads", info.parking_pads,
                                              kernel::QueueDiscipline::priority);
  if (info.chargers > 0)
    chargers = std::make_unique<kernel::Resource>(sim, info.id + ".chargers", info.chargers);
}

void Vertiport::count_movement(double time_s) {
  const auto hour = static_cast<std::size_t>(std::max(0.0, std::floor(time_s / 3600.0)));
  if (movements_per_hour.size() <= hour) movements_per_hour.resize(hour + 1, 0);
  ++movements_per_hour[hour];
}

}  // namespace vertisim::network
