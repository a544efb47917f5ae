#pragma once
// The study's flight table of one distance: both directions, every day and departure slot of
// the wind period (paper §V "Processing wind data"), and its on-disk cache.
//
// A cache file holds one distance under a key: a hash of everything that determines the flights
// (route, wind plugin with its parameters and version, aircraft, profile, period, departure
// grid, passengers, seed). A file whose key differs is not read, so a study that only changes
// its clustering or planning flies nothing again, and one that changes the wind flies anew.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vertisim::study {

struct StudySpec;

struct DistanceFlights {
  double distance_m = 0.0;
  int days = 0;
  int slots = 24;  // departures per day
  // Indexed by index(direction, day, slot); direction 0 = origin → destination, 1 = back.
  std::vector<double> duration_s, energy_j, soc_used;
  std::vector<std::uint32_t> rta_fallbacks;

  std::size_t index(int direction, int day, int slot) const {
    return (static_cast<std::size_t>(direction) * static_cast<std::size_t>(days) +
            static_cast<std::size_t>(day)) *
               static_cast<std::size_t>(slots) +
           static_cast<std::size_t>(slot);
  }
  std::size_t size() const { return 2 * static_cast<std::size_t>(days) * slots; }
  void resize(int days_, int slots_);
};

// The cache key of one distance's flights: every input that determines them — both endpoints,
// the wind and aircraft plugins (`*_identity`: name, version and parameters), the flight
// profile, the period, the departure grid, the passengers and the scenario seed (plugin seeds
// derive from it) — and nothing else (clustering, planning and validation do not change it).
std::string flights_key(const StudySpec& study, double distance_m, const std::string& wind_identity,
                        const std::string& aircraft_identity);

// Reads the cache file of `key`; false when it is missing, written for another key, or damaged
// (a damaged file is ignored and overwritten later, never trusted).
bool read_cached_flights(const std::filesystem::path& file, const std::string& key,
                         DistanceFlights& out);
// Writes atomically (temporary file, then rename).
void write_cached_flights(const std::filesystem::path& file, const std::string& key,
                          const DistanceFlights& flights);

}  // namespace vertisim::study
