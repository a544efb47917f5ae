#pragma once
// A vertiport on the event kernel: its node-link layout reduced to what the day simulation
// needs (docs/scenario-reference.md, `network`), and the kernel resources it is made of.
//
// Layout: FATO/TLOF pads, parking pads (`chargers` of them carry a charger) and the taxiways
// between them, given as taxi times pad -> FATO and FATO -> pad. The counts come from the
// network's sdk::VertiportInfo (what policies see); the times from a VertiportLayout.
//
// Resources (kernel::Resource, identical units each):
// - fato:    `fato_pads` units, priority queue (arrivals holding at the fix before departures by
//            default). A take-off or landing holds one unit for the movement (hover climb /
//            hover descent) and then for `fato_separation_s` more: the next movement on that FATO
//            can start only then.
// - pads:    `parking_pads` units, priority queue (FIFO among equals: an aircraft that declared
//            minimum energy goes first). An aircraft on the ground holds one from the moment a
//            pad is assigned to it at the approach fix (so it never lands without a pad to go to)
//            until its take-off starts. An arriving aircraft with no free pad holds at the fix.
// - chargers: `chargers` units, FIFO (absent when the vertiport has none). A charger belongs to a
//            pad; an aircraft that charges holds a pad and a charger. Pads are interchangeable:
//            an aircraft granted a charger is taken to be on (or moved without cost to) a pad
//            that has one.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/resource.hpp"
#include "vertisim/sdk/network.hpp"

namespace vertisim::network {

// The timing of a vertiport's layout. Our defaults (not from the paper): taxi ≈ 110 m at
// VertiSim's 3.7 m/s each way, 30 s of separation after each FATO movement.
struct VertiportLayout {
  double fato_separation_s = 30.0;  // FATO blocked after each take-off or landing
  double taxi_out_s = 30.0;         // parking pad -> FATO
  double taxi_in_s = 30.0;          // FATO -> parking pad
};

struct LayoutPreset {
  std::string_view name;
  int fato_pads = 1;
  VertiportLayout layout;
};

// Named presets:
//   single_fato  1 FATO, taxi 30 s out / 30 s in, separation 30 s
//   two_fato     2 FATOs, taxi 45 s out / 45 s in (a larger apron), separation 30 s
const std::vector<LayoutPreset>& layout_presets();
// The preset of that name, or nullopt.
std::optional<LayoutPreset> find_layout_preset(std::string_view name);
// Sets the FATO count of `info` and the times of `layout` from the preset; parking pads and
// chargers stay as given. Throws std::invalid_argument naming the known presets.
void apply_layout_preset(std::string_view name, sdk::VertiportInfo& info, VertiportLayout& layout);

// Priorities of the FATO queue (smaller first).
inline constexpr int kArrivalPriority = 0;
inline constexpr int kDeparturePriority = 1;

// One vertiport during a run: its resources and counters.
struct Vertiport {
  // Throws std::invalid_argument for fato_pads < 1, negative counts, chargers > parking_pads, or
  // negative / non-finite times.
  Vertiport(kernel::Simulator& sim, const sdk::VertiportInfo& info, const VertiportLayout& layout,
            bool arrivals_first);

  VertiportLayout layout;
  std::unique_ptr<kernel::Resource> fato;
  std::unique_ptr<kernel::Resource> pads;      // null when parking_pads == 0
  std::unique_ptr<kernel::Resource> chargers;  // null when chargers == 0
  int fato_priority_arrival = kArrivalPriority;
  int fato_priority_departure = kDeparturePriority;

  int fato_in_separation = 0;  // FATO units held by a separation timer, not by an aircraft
  std::uint64_t departures = 0;
  std::uint64_t arrivals = 0;
  std::uint64_t passengers_departed = 0;
  std::uint64_t passengers_arrived = 0;
  std::uint64_t holds = 0;  // arrivals that had to hold at the fix
  double hold_s = 0.0;
  double max_hold_s = 0.0;
  double departure_queue_s = 0.0;       // time departing aircraft waited for the FATO
  std::vector<int> movements_per_hour;  // take-offs + landings by hour of the run

  int free_pads() const { return pads ? pads->capacity() - pads->in_use() : 0; }
  int free_chargers() const { return chargers ? chargers->capacity() - chargers->in_use() : 0; }
  void count_movement(double time_s);
};

}  // namespace vertisim::network
