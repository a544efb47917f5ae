#include "flight/atmosphere.hpp"

#include <gtest/gtest.h>

namespace vertisim::flight {
namespace {

TEST(Atmosphere, SeaLevelIsStandard) {
  const AtmosphereState s = isa(0.0);
  EXPECT_NEAR(s.temperature_k, 288.15, 1e-12);
  EXPECT_NEAR(s.pressure_pa, 101325.0, 1e-9);
  EXPECT_NEAR(s.density_kgpm3, 1.225, 1e-5);
  EXPECT_NEAR(isa_density(0.0), 1.225, 1e-5);
}

TEST(Atmosphere, At1500FeetMatchesTheIsaTable) {
  // 1500 ft = 457.2 m geometric (457.17 m geopotential): T = 285.178 K, ρ = 1.1721 kg/m³
  // (ICAO table: 1.1725 at 450 m', 1.1713 at 460 m').
  const AtmosphereState s = isa(1500.0 * 0.3048);
  EXPECT_NEAR(s.temperature_k, 288.15 - 0.0065 * geopotential_altitude_m(457.2), 1e-9);
  EXPECT_NEAR(s.temperature_k, 285.178, 1e-3);
  EXPECT_NEAR(s.density_kgpm3, 1.1721, 2e-4);
  EXPECT_NEAR(s.pressure_pa, 95951.0, 30.0);
}

TEST(Atmosphere, TropopauseAndStratosphere) {
  const AtmosphereState t = isa_at_geopotential(11000.0);
  EXPECT_NEAR(t.temperature_k, 216.65, 1e-9);
  EXPECT_NEAR(t.pressure_pa, 22632.1, 1.0);
  EXPECT_NEAR(t.density_kgpm3, 0.36392, 1e-4);
  const AtmosphereState s = isa_at_geopotential(15000.0);
  EXPECT_NEAR(s.temperature_k, 216.65, 1e-9);
  EXPECT_NEAR(s.pressure_pa, 12044.6, 2.0);
}

TEST(Atmosphere, GeopotentialRoundTrip) {
  for (double h : {0.0, 457.2, 3000.0, 11000.0}) {
    EXPECT_NEAR(geometric_altitude_m(geopotential_altitude_m(h)), h, 1e-9);
  }
  EXPECT_LT(geopotential_altitude_m(1000.0), 1000.0);
}

TEST(Atmosphere, DensityFallsWithAltitude) {
  double previous = isa_density(-500.0);
  for (double h = 0.0; h <= 5000.0; h += 250.0) {
    const double rho = isa_density(h);
    EXPECT_LT(rho, previous);
    previous = rho;
  }
}

}  // namespace
}  // namespace vertisim::flight
