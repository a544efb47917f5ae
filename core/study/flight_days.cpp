#include "study/flight_days.hpp"

#include <cstring>
#include <fstream>
#include <type_traits>

#include "config/content_hash.hpp"
#include "config/yaml_tree.hpp"
#include "geo/great_circle.hpp"
#include "study/study_spec.hpp"
#include "vertisim/sdk/atomic_file.hpp"

namespace vertisim::study {
namespace {

// Format: magic, key, distance, days, slots, then the four arrays in native byte order (a cache
// is a local file of this machine, not an exchange format).
constexpr char kMagic[8] = {'V', 'S', 'F', 'L', 'T', '0', '0', '1'};

template <class T>
void put(std::ostream& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
bool get(std::istream& in, T& v) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&v), sizeof v));
}
template <class T>
void put_array(std::ostream& out, const std::vector<T>& v) {
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
bool get_array(std::istream& in, std::vector<T>& v) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(v.data()),
                                   static_cast<std::streamsize>(v.size() * sizeof(T))));
}

}  // namespace

std::string flights_key(const StudySpec& s, double distance_m, const std::string& wind_version,
                        const std::string& aircraft_version) {
  const sdk::GeoPoint a =
      s.base.network.vertiports[static_cast<std::size_t>(s.origin_index)].position;
  const sdk::GeoPoint b = geo::destination(a, s.course_rad, distance_m);
  config::ContentHash h;
  h.add("vertisim study flights v1")
      .add(a.lat_deg)
      .add(a.lon_deg)
      .add(b.lat_deg)
      .add(b.lon_deg)
      .add(s.base.wind.name)
      .add(wind_version)
      .add(config::to_yaml(s.base.wind.params))
      .add(s.base.aircraft.name)
      .add(aircraft_version)
      .add(config::to_yaml(s.base.aircraft.params))
      .add(config::to_yaml(s.base.flight_profile))
      .add(static_cast<double>(s.period_start_unix_s))
      .add(static_cast<double>(s.period_end_unix_s))
      .add(s.departure_step_s)
      .add(static_cast<double>(s.passengers))
      .add(static_cast<double>(s.base.seed));
  return h.hex();
}

void DistanceFlights::resize(int days_, int slots_) {
  days = days_;
  slots = slots_;
  duration_s.assign(size(), 0.0);
  energy_j.assign(size(), 0.0);
  soc_used.assign(size(), 0.0);
  rta_fallbacks.assign(size(), 0);
}

bool read_cached_flights(const std::filesystem::path& file, const std::string& key,
                         DistanceFlights& out) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  char magic[sizeof kMagic];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0) return false;
  std::uint32_t key_size = 0;
  if (!get(in, key_size) || key_size != key.size()) return false;
  std::string stored(key_size, '\0');
  if (!in.read(stored.data(), key_size) || stored != key) return false;
  DistanceFlights f;
  std::int32_t days = 0, slots = 0;
  if (!get(in, f.distance_m) || !get(in, days) || !get(in, slots)) return false;
  if (days <= 0 || slots <= 0 || days > 1'000'000 || slots > 100'000) return false;
  f.resize(days, slots);
  if (!get_array(in, f.duration_s) || !get_array(in, f.energy_j) || !get_array(in, f.soc_used) ||
      !get_array(in, f.rta_fallbacks))
    return false;
  if (in.peek() != std::char_traits<char>::eof()) return false;  // trailing bytes: not ours
  out = std::move(f);
  return true;
}

void write_cached_flights(const std::filesystem::path& file, const std::string& key,
                          const DistanceFlights& f) {
  std::filesystem::create_directories(file.parent_path());
  sdk::AtomicFile atomic(file);
  std::ostream& out = atomic.stream();
  out.write(kMagic, sizeof kMagic);
  put(out, static_cast<std::uint32_t>(key.size()));
  out.write(key.data(), static_cast<std::streamsize>(key.size()));
  put(out, f.distance_m);
  put(out, static_cast<std::int32_t>(f.days));
  put(out, static_cast<std::int32_t>(f.slots));
  put_array(out, f.duration_s);
  put_array(out, f.energy_j);
  put_array(out, f.soc_used);
  put_array(out, f.rta_fallbacks);
  atomic.commit();
}

}  // namespace vertisim::study
