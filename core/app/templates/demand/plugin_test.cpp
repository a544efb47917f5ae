// Unit test of @NAME@: configured as the host configures it
// (vertisim/sdk/testing.hpp), then
// asked for a day of passengers.
#include <gtest/gtest.h>

#include <algorithm>

#include "@MODEL@.hpp"
#include "vertisim/sdk/testing.hpp"

namespace {

namespace sdk = vertisim::sdk;
namespace kit = vertisim::sdk::testing;
using @MODEL@_plugin::@CLASS@;

TEST(@CLASS@, GeneratesEveryDirectionSorted) {
  @CLASS@ model;
  kit::configure(model, kit::params({{"passengers_per_direction_per_day", "50"}}));
  const auto requests = model.generate(kit::network({"A", "B"}), 86400.0);
  ASSERT_EQ(requests.size(), 100u);
  EXPECT_TRUE(std::is_sorted(requests.begin(), requests.end(), [](const auto& a, const auto& b) {
    return a.arrival_time_s < b.arrival_time_s;
  }));
  for (const auto& r : requests) {
    EXPECT_NE(r.origin, r.destination);
    EXPECT_GE(r.arrival_time_s, 0.0);
    EXPECT_LT(r.arrival_time_s, 86400.0);
  }
}

TEST(@CLASS@, TheSameSeedGivesTheSamePassengers) {
  @CLASS@ one, two, other;
  kit::configure(one, kit::params(), 11);
  kit::configure(two, kit::params(), 11);
  kit::configure(other, kit::params(), 12);
  const auto network = kit::network({"A", "B"});
  const auto a = one.generate(network, 86400.0);
  const auto b = two.generate(network, 86400.0);
  const auto c = other.generate(network, 86400.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].arrival_time_s, b[i].arrival_time_s);
  EXPECT_NE(a.front().arrival_time_s, c.front().arrival_time_s);
}

}  // namespace
