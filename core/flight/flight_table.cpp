#include "flight/flight_table.hpp"

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <thread>

#include "vertisim/sdk/json_text.hpp"

namespace vertisim::flight {
namespace {

// Flights a worker claims at once: small enough to balance two threads, large enough that the
// shared counter is not contended.
constexpr std::size_t kChunk = 64;

void put_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

void put_uint(std::string& out, std::uint64_t v) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

// CSV field: quoted only if needed.
void put_field(std::string& out, const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) {
    out += s;
    return;
  }
  out += '"';
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
}

struct Work {
  const FlightPlan* plan;
  std::uint32_t route;
};

}  // namespace

std::vector<double> hourly_departures(double start_s, double end_s, double step_s) {
  if (!(step_s > 0.0)) throw std::invalid_argument("hourly_departures: step must be positive");
  std::vector<double> out;
  if (!(end_s > start_s)) return out;
  const auto n = static_cast<std::size_t>(std::ceil((end_s - start_s) / step_s));
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = start_s + static_cast<double>(i) * step_s;
    if (t >= end_s) break;
    out.push_back(t);
  }
  return out;
}

FlightTable compute_flight_table(const FlightTableSpec& spec, const sdk::WindModel& wind,
                                 const sdk::AircraftModel& aircraft, const ProfileSpec& profile,
                                 const ProgressFn& progress) {
  FlightTable table;
  // Plans, one per route direction, built once.
  std::vector<std::unique_ptr<FlightPlan>> plans;
  for (const TableRoute& r : spec.routes) {
    const Route forward(r.origin.position, r.destination.position, profile.waypoint_spacing_m);
    const auto add = [&](const TableEndpoint& o, const TableEndpoint& d, Route route) {
      table.routes.push_back(FlightTableRoute{o.name, d.name, route.distance_m()});
      try {
        plans.push_back(
            std::make_unique<FlightPlan>(std::move(route), profile, o.elevation_m, d.elevation_m));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("route " + o.name + " -> " + d.name + ": " + e.what());
      }
    };
    if (spec.both_directions) {
      Route back = forward.reversed();
      add(r.origin, r.destination, forward);
      add(r.destination, r.origin, std::move(back));
    } else {
      add(r.origin, r.destination, forward);
    }
  }
  const std::size_t departures = spec.departure_times_s.size();
  const std::size_t total = plans.size() * departures;
  table.rows.resize(total);
  if (total == 0) {
    if (progress) progress(0, 0);
    return table;
  }

  FlightConditions base;
  base.passengers = spec.passengers;
  base.initial_soc = spec.initial_soc;
  base.want_trajectory = false;

  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable cv;
  std::exception_ptr error;

  // Progress is reported about every 0.5 % (and at the end), not after every chunk.
  const std::size_t report_step = std::max<std::size_t>(kChunk, total / 200);

  // Flies rows [begin, end) into their fixed slots; `result` is the caller's reused buffer.
  const auto run = [&](std::size_t begin, std::size_t end, FlightResult& result) {
    FlightConditions c = base;
    for (std::size_t k = begin; k < end; ++k) {
      const std::size_t d = k / departures;
      c.departure_time_s = spec.departure_times_s[k % departures];
      fly(*plans[d], c, wind, aircraft, result);
      FlightTableRow& row = table.rows[k];
      row.route = static_cast<std::uint32_t>(d);
      row.departure_time_s = c.departure_time_s;
      row.duration_s = result.duration_s;
      row.energy_j = result.energy_j;
      row.soc_used = result.soc_used;
      row.rta_fallbacks = result.rta_fallbacks;
      row.check_failures = result.check_failures;
    }
  };

  const auto worker = [&] {
    FlightResult result;  // reused: no allocation per flight
    try {
      while (!stop.load(std::memory_order_relaxed)) {
        const std::size_t begin = next.fetch_add(kChunk, std::memory_order_relaxed);
        if (begin >= total) break;
        const std::size_t end = std::min(total, begin + kChunk);
        run(begin, end, result);
        const std::size_t before = done.fetch_add(end - begin, std::memory_order_release);
        const std::size_t after = before + (end - begin);
        // Wake the reporting thread only when progress crosses a reporting step.
        if (after == total || before / report_step != after / report_step) cv.notify_one();
      }
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      stop.store(true);
      cv.notify_one();
    }
  };

  unsigned threads = spec.threads == 0 ? std::thread::hardware_concurrency() : spec.threads;
  threads = std::max(1u, threads);
  const std::size_t chunks = (total + kChunk - 1) / kChunk;
  if (threads > chunks) threads = static_cast<unsigned>(chunks);

  if (threads == 1) {
    // Inline on the calling thread, reporting progress between chunks.
    FlightResult result;
    for (std::size_t begin = 0; begin < total; begin += kChunk) {
      const std::size_t end = std::min(total, begin + kChunk);
      run(begin, end, result);
      if (progress && end < total && begin / report_step != end / report_step) progress(end, total);
    }
    if (progress) progress(total, total);
    return table;
  }

  {
    std::vector<std::jthread> pool;
    pool.reserve(threads);
    for (unsigned i = 0; i < threads; ++i) pool.emplace_back(worker);
    // Report progress from this thread until every flight is done or a worker failed. (A
    // notification lost between the predicate and the wait costs at most one timeout.)
    std::size_t reported = 0;
    std::unique_lock lock(mutex);
    while (true) {
      cv.wait_for(lock, std::chrono::milliseconds(200), [&] {
        const std::size_t now = done.load(std::memory_order_acquire);
        return stop.load() || now >= total || now / report_step != reported / report_step;
      });
      if (stop.load()) break;
      const std::size_t now = done.load(std::memory_order_acquire);
      if (now >= total) break;
      if (now / report_step != reported / report_step) {
        reported = now;
        lock.unlock();
        if (progress) {
          try {
            progress(now, total);
          } catch (...) {
            stop.store(true);  // let the workers finish early, then propagate
            throw;
          }
        }
        lock.lock();
      }
    }
  }  // joins the workers
  if (error) std::rethrow_exception(error);
  if (progress) progress(total, total);
  return table;
}

void write_flight_table_csv(const FlightTable& table, std::ostream& out) {
  std::string buf;
  buf.reserve(1 << 16);
  buf +=
      "origin,destination,distance_m,departure_time_s,duration_s,energy_j,soc_used,"
      "rta_fallbacks\n";
  for (const FlightTableRow& row : table.rows) {
    const FlightTableRoute& r = table.route_of(row);
    put_field(buf, r.origin);
    buf += ',';
    put_field(buf, r.destination);
    buf += ',';
    put_number(buf, r.distance_m);
    buf += ',';
    put_number(buf, row.departure_time_s);
    buf += ',';
    put_number(buf, row.duration_s);
    buf += ',';
    put_number(buf, row.energy_j);
    buf += ',';
    put_number(buf, row.soc_used);
    buf += ',';
    put_uint(buf, row.rta_fallbacks);
    buf += '\n';
    if (buf.size() > (1 << 16) - 256) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

void write_phase_table_csv(const FlightResult& result, std::ostream& out) {
  std::string buf =
      "phase,duration_s,distance_m,mean_tas_mps,mean_ground_speed_mps,mean_power_w,energy_j\n";
  const auto row = [&](std::string_view name, double duration, double distance, double tas,
                       double gs, double power, double energy) {
    buf += name;
    for (double v : {duration, distance, tas, gs, power, energy}) {
      buf += ',';
      put_number(buf, v);
    }
    buf += '\n';
  };
  double tas_time = 0.0;
  double distance = 0.0;
  for (const PhaseResult& p : result.phases) {
    row(sdk::to_string(p.phase), p.duration_s, p.distance_m, p.mean_tas_mps,
        p.mean_ground_speed_mps, p.mean_power_w, p.energy_j);
    tas_time += p.mean_tas_mps * p.duration_s;
    distance += p.distance_m;
  }
  const double d = result.duration_s;
  row("total", d, distance, d > 0 ? tas_time / d : 0.0, d > 0 ? distance / d : 0.0,
      d > 0 ? result.energy_j / d : 0.0, result.energy_j);
  out << buf;
}

void write_phase_table_json(const FlightResult& r, std::ostream& out) {
  std::string buf = "{";
  const auto key = [&](std::string_view k) {
    if (buf.back() != '{') buf += ',';
    sdk::append_json_string(buf, k);
    buf += ':';
  };
  const auto num = [&](std::string_view k, double v) {
    key(k);
    sdk::append_json_number(buf, v);
  };
  num("departure_time_s", r.departure_time_s);
  num("arrival_time_s", r.arrival_time_s());
  num("duration_s", r.duration_s);
  num("distance_m", r.distance_m);
  num("energy_j", r.energy_j);
  num("energy_kwh", r.energy_j / 3.6e6);
  num("mass_kg", r.mass_kg);
  num("initial_soc", r.initial_soc);
  num("final_soc", r.final_soc);
  num("soc_used", r.soc_used);
  key("below_reserve");
  buf += r.below_reserve ? "true" : "false";
  num("cruise_segments", r.cruise_segments);
  num("rta_fallbacks", r.rta_fallbacks);
  num("check_failures", r.check_failures);
  key("phases");
  buf += '[';
  for (std::size_t i = 0; i < r.phases.size(); ++i) {
    const PhaseResult& p = r.phases[i];
    buf += i == 0 ? "{" : ",{";
    key("phase");
    sdk::append_json_string(buf, sdk::to_string(p.phase));
    num("duration_s", p.duration_s);
    num("distance_m", p.distance_m);
    num("mean_tas_mps", p.mean_tas_mps);
    num("mean_ground_speed_mps", p.mean_ground_speed_mps);
    num("mean_power_w", p.mean_power_w);
    num("energy_j", p.energy_j);
    buf += '}';
  }
  buf += ']';
  if (!r.trajectory.empty()) {
    key("trajectory");
    buf += '[';
    for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
      const TrajectoryPoint& p = r.trajectory[i];
      buf += i == 0 ? "{" : ",{";
      num("time_s", p.time_s);
      num("lat_deg", p.lat_deg);
      num("lon_deg", p.lon_deg);
      num("altitude_m", p.altitude_m);
      num("soc", p.soc);
      buf += '}';
    }
    buf += ']';
  }
  buf += "}\n";
  out << buf;
}

void write_trajectory_csv(const FlightResult& result, std::ostream& out) {
  std::string buf = "time_s,lat_deg,lon_deg,altitude_m,soc\n";
  for (const TrajectoryPoint& p : result.trajectory) {
    put_number(buf, p.time_s);
    for (double v : {p.lat_deg, p.lon_deg, p.altitude_m, p.soc}) {
      buf += ',';
      put_number(buf, v);
    }
    buf += '\n';
  }
  out << buf;
}

}  // namespace vertisim::flight
