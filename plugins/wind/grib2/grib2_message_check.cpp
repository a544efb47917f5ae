#include "grib2_message_check.hpp"

#include <sys/types.h>

#include <array>
#include <bit>
#include <cstring>
#include <optional>
#include <stdexcept>

namespace vertisim::plugins {
namespace {

std::uint64_t big_endian(const std::uint8_t* p, int octets) {
  std::uint64_t v = 0;
  for (int i = 0; i < octets; ++i) v = (v << 8) | p[i];
  return v;
}

std::uint64_t octets_for_bits(std::uint64_t bits) {
  return bits / 8 + (bits % 8 != 0);
}

[[noreturn]] void refuse(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what);
}

// Bits of section 7, most significant first, as GRIB packs them.
class BitReader {
 public:
  BitReader(const std::uint8_t* data, std::uint64_t octets) : data_(data), bits_(octets * 8) {}
  std::uint64_t remaining() const { return bits_ - pos_; }
  void skip_to_octet() { pos_ = octets_for_bits(pos_) * 8; }
  void skip(std::uint64_t bits) { pos_ += bits; }
  // The caller has checked that `width` (at most 32) bits remain.
  std::uint64_t take(int width) {
    std::uint64_t v = 0;
    for (int i = 0; i < width; ++i, ++pos_)
      v = (v << 1) | ((data_[pos_ / 8] >> (7 - pos_ % 8)) & 1U);
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::uint64_t bits_;
  std::uint64_t pos_ = 0;
};

struct Grid {
  std::uint64_t points = 0;
};

struct Representation {
  std::uint64_t values = 0;
  int template_number = 0;
  std::span<const std::uint8_t> section;
};

// The octets a template's fixed part needs, section header included; 0 for an unsupported one.
std::uint64_t grid_template_octets(std::uint64_t t) {
  switch (t) {
    case 0: return 72;   // latitude/longitude
    case 1: return 84;   // rotated latitude/longitude
    case 10: return 72;  // Mercator
    case 20: return 65;  // polar stereographic
    case 30: return 81;  // Lambert conformal
    case 40: return 72;  // Gaussian
    default: return 0;
  }
}
std::uint64_t product_template_octets(std::uint64_t t) {
  switch (t) {
    case 0: return 34;  // analysis or forecast at a level
    case 1: return 37;  // ... of an ensemble member
    case 8: return 58;  // ... over a time interval, with at least one time range
    default: return 0;
  }
}
std::uint64_t representation_template_octets(std::uint64_t t) {
  switch (t) {
    case 0: return 21;  // simple packing
    case 2: return 47;  // complex packing
    case 3: return 49;  // complex packing and spatial differencing
    default: return 0;
  }
}

std::string sec(int number) {
  return "section " + std::to_string(number);
}

void check_grid(std::span<const std::uint8_t> s, Grid& grid, const std::string& where) {
  if (s.size() < 14)
    refuse(where, sec(3) + " has " + std::to_string(s.size()) + " bytes, at least 14 expected");
  if (s[5] != 0)
    refuse(where, "grid definition source " + std::to_string(s[5]) +
                      " (a predefined grid) is not supported, 0 (a grid template) expected");
  const std::uint64_t t = big_endian(&s[12], 2);
  const std::uint64_t need = grid_template_octets(t);
  if (need == 0)
    refuse(where, "grid definition template 3." + std::to_string(t) +
                      " is not supported (3.0, 3.1, 3.10, 3.20, 3.30, 3.40 are)");
  if (s.size() < need)
    refuse(where, sec(3) + " (template 3." + std::to_string(t) + ") has " +
                      std::to_string(s.size()) + " bytes, the template needs " +
                      std::to_string(need));
  if (s[10] != 0) refuse(where, "a quasi-regular grid (a list of points per row) is not supported");
  // ecCodes 2.28's Lambert and Mercator iterators free their coordinates when the inverse
  // projection does not converge and then free them again (a double free): Lambert's on an
  // ellipsoid only, Mercator's on a sphere too when a NaN reaches it. Those grids must be on a
  // sphere (code table 3.2: 0, 1, 6, 8, as NOAA's are), Mercator's with a radius and latitudes
  // the projection is defined for.
  const int shape = s[14];
  const bool sphere = shape == 0 || shape == 1 || shape == 6 || shape == 8;
  if ((t == 10 || t == 30) && !sphere) {
    refuse(where, std::string("a ") + (t == 10 ? "Mercator" : "Lambert conformal") +
                      " grid on an ellipsoidal earth (shape of the earth " + std::to_string(shape) +
                      ") is not supported, a sphere (0, 1, 6, 8) expected");
  }
  if (t == 10) {
    const auto microdegrees = [&](std::size_t at) {  // GRIB2 signed: sign bit, magnitude
      return static_cast<double>(big_endian(&s[at], 4) & 0x7fffffffU) * 1e-6;
    };
    if (shape == 1 && (big_endian(&s[16], 4) == 0 || big_endian(&s[16], 4) == 0xffffffffU))
      refuse(where, "a Mercator grid on a sphere of radius 0 (or missing)");
    if (microdegrees(38) >= 90.0 || microdegrees(47) >= 90.0)
      refuse(where,
             "a Mercator grid whose first point or true-scale latitude is not between -90 "
             "and 90 degrees");
  }
  // ecCodes' Gaussian iterator allocates 2 N latitudes in an int (a negative size aborts the
  // process) and computes them in O(N^2): N from 1 to 8000 (the finest operational grids are
  // below), and enough parallels for the grid's Nj.
  if (t == 40) {
    const std::uint64_t n = big_endian(&s[67], 4), nj = big_endian(&s[34], 4);
    if (n == 0 || n > 8000 || 2 * n < nj)
      refuse(where, "a Gaussian grid with N = " + std::to_string(n) +
                        " parallels between a pole and the equator, from 1 to 8000 and at least "
                        "half of its Nj = " +
                        std::to_string(nj) + " expected");
  }
  grid.points = big_endian(&s[6], 4);
  const std::uint64_t ni = big_endian(&s[30], 4), nj = big_endian(&s[34], 4);
  if (ni * nj != grid.points)
    refuse(where, "the grid's " + std::to_string(ni) + " x " + std::to_string(nj) +
                      " points do not match its " + std::to_string(grid.points) + " data points");
  if (grid.points == 0) refuse(where, "a grid of 0 points");
  if (grid.points > kMaxGrib2Points)
    refuse(where, "a grid of " + std::to_string(grid.points) + " points (at most " +
                      std::to_string(kMaxGrib2Points) + " are read)");
}

void check_product(std::span<const std::uint8_t> s, const std::string& where) {
  if (s.size() < 9)
    refuse(where, sec(4) + " has " + std::to_string(s.size()) + " bytes, at least 9 expected");
  const std::uint64_t coordinates = big_endian(&s[5], 2);
  const std::uint64_t t = big_endian(&s[7], 2);
  std::uint64_t need = product_template_octets(t);
  if (need == 0)
    refuse(where, "product definition template 4." + std::to_string(t) +
                      " is not supported (4.0, 4.1, 4.8 are)");
  if (t == 8 && s.size() >= need) {
    const std::uint64_t ranges = s[41];
    if (ranges == 0) refuse(where, "product definition template 4.8 with 0 time ranges");
    need = 46 + 12 * ranges;
  }
  need += 4 * coordinates;
  if (s.size() < need)
    refuse(where, sec(4) + " (template 4." + std::to_string(t) + ", " +
                      std::to_string(coordinates) + " coordinate values) has " +
                      std::to_string(s.size()) + " bytes, " + std::to_string(need) + " expected");
}

void check_representation(std::span<const std::uint8_t> s, const Grid& grid, Representation& r,
                          const std::string& where) {
  if (s.size() < 11)
    refuse(where, sec(5) + " has " + std::to_string(s.size()) + " bytes, at least 11 expected");
  r.values = big_endian(&s[5], 4);
  r.template_number = static_cast<int>(big_endian(&s[9], 2));
  r.section = s;
  const std::uint64_t need = representation_template_octets(r.template_number);
  // Not 5.40, JPEG 2000: ecCodes 2.28's grib_openjpeg_decode writes past the values for a code
  // stream declaring a larger image (4 x 16387 samples for 12 values, a fuzz finding).
  if (need == 0)
    refuse(where, "data representation template 5." + std::to_string(r.template_number) +
                      " is not supported (5.0, 5.2, 5.3 are; repack the file with simple or "
                      "complex packing, e.g. grib_set -r -s packingType=grid_simple)");
  if (s.size() < need)
    refuse(where, sec(5) + " (template 5." + std::to_string(r.template_number) + ") has " +
                      std::to_string(s.size()) + " bytes, the template needs " +
                      std::to_string(need));
  if (r.values > grid.points)
    refuse(where, sec(5) + " counts " + std::to_string(r.values) + " values on a grid of " +
                      std::to_string(grid.points) + " points");
}

// Complex packing (templates 5.2 and 5.3): what section 7 must hold, in order, each part from
// an octet boundary.
void check_complex_data(const Representation& r, std::span<const std::uint8_t> data,
                        const std::string& where) {
  const auto& s = r.section;
  const int bits_per_value = s[19];
  const std::uint64_t groups = big_endian(&s[31], 4);
  const std::uint64_t width_reference = s[35];
  const int width_bits = s[36];
  const std::uint64_t length_reference = big_endian(&s[37], 4);
  const std::uint64_t length_increment = s[41];
  const std::uint64_t last_length = big_endian(&s[42], 4);
  const int length_bits = s[46];
  const auto fail = [&](const std::string& what) {
    refuse(where,
           "complex packing (template 5." + std::to_string(r.template_number) + "): " + what);
  };
  if (bits_per_value > 32 || width_bits > 32 || length_bits > 32)
    fail("bits per value " + std::to_string(bits_per_value) + ", per group width " +
         std::to_string(width_bits) + ", per group length " + std::to_string(length_bits) +
         " (at most 32 each)");
  if (groups > r.values || (groups == 0 && r.values > 0))
    fail(std::to_string(groups) + " groups for " + std::to_string(r.values) + " values");

  BitReader bits(data.data(), data.size());
  const auto need = [&](std::uint64_t n, const char* what) {
    if (bits.remaining() < n)
      fail("section 7 ends before the " + std::string(what) + " (" +
           std::to_string(octets_for_bits(n)) + " bytes needed, " +
           std::to_string(bits.remaining() / 8) + " left)");
  };
  if (r.template_number == 3) {
    // Order 0 is how ecCodes itself writes 5.3 without differencing: no extra descriptors.
    const std::uint64_t order = s[47], octets = s[48];
    if (order > 2)
      fail("order of spatial differencing " + std::to_string(order) + ", 0, 1 or 2 expected");
    if (order > 0 && (octets == 0 || octets > 4))
      fail(std::to_string(octets) + " octets per extra descriptor, 1 to 4 expected");
    if (order > 0) {
      need((order + 1) * octets * 8, "spatial differencing descriptors");
      bits.skip((order + 1) * octets * 8);
    }
  }
  need(groups * bits_per_value, "group references");
  bits.skip(groups * bits_per_value);
  bits.skip_to_octet();

  need(groups * width_bits, "group widths");
  BitReader widths = bits;
  bits.skip(groups * width_bits);
  bits.skip_to_octet();
  need(groups * length_bits, "group lengths");
  BitReader lengths = bits;
  bits.skip(groups * length_bits);
  bits.skip_to_octet();

  std::uint64_t total_length = 0, group_bits = 0;
  for (std::uint64_t g = 0; g < groups; ++g) {
    const std::uint64_t width = width_reference + widths.take(width_bits);
    const std::uint64_t scaled = lengths.take(length_bits);
    const std::uint64_t length =
        g + 1 == groups ? last_length : length_reference + scaled * length_increment;
    total_length += length;
    if (total_length > r.values)
      fail("the group lengths add up to more than the " + std::to_string(r.values) + " values");
    if (width > 32)
      fail("group " + std::to_string(g + 1) + " is " + std::to_string(width) +
           " bits wide (at most 32)");
    group_bits += width * length;
  }
  if (total_length != r.values)
    fail("the group lengths add up to " + std::to_string(total_length) + ", not the " +
         std::to_string(r.values) + " values");
  need(group_bits, "groups' values");
}

void check_data(std::span<const std::uint8_t> s, const Representation& r,
                const std::string& where) {
  const auto data = s.subspan(5);
  if (r.template_number == 0) {
    const std::uint64_t bits_per_value = r.section[19];
    const std::uint64_t need = octets_for_bits(r.values * bits_per_value);
    if (data.size() < need)
      refuse(where, sec(7) + " holds " + std::to_string(data.size()) + " bytes of data, " +
                        std::to_string(r.values) + " values of " + std::to_string(bits_per_value) +
                        " bits need " + std::to_string(need));
  } else if (r.template_number == 2 || r.template_number == 3) {
    check_complex_data(r, data, where);
  }
}

}  // namespace

bool read_grib_message(std::FILE* file, std::uint64_t file_size, std::uint64_t& offset,
                       GribMessage& out, const std::string& where) {
  // Find "GRIB" with a sliding window; the bytes before it are not a message.
  std::array<std::uint8_t, 16> head{};
  std::uint32_t window = 0;
  std::uint64_t seen = 0;
  while (true) {
    const int c = std::getc(file);
    if (c == EOF) return false;
    ++offset;
    window = (window << 8) | static_cast<std::uint32_t>(c);
    if (++seen >= 4 && window == 0x47524942U) break;  // "GRIB"
  }
  const std::uint64_t start = offset - 4;
  std::memcpy(head.data(), "GRIB", 4);
  const std::size_t rest = std::fread(&head[4], 1, 12, file);
  offset += rest;
  const int edition = head[7];
  out = GribMessage{edition, start, {}};
  const auto at = " at byte " + std::to_string(start);
  const std::uint64_t available = file_size > start ? file_size - start : 0;
  if (rest < 4 || (edition == 2 && rest < 12))
    refuse(where, "the file ends inside the indicator section (section 0) of the message" + at);
  if (edition == 1) {
    const std::uint64_t length = big_endian(&head[4], 3);
    if (length < 8 + 4 || length > available)
      refuse(where, "the edition 1 message" + at + " claims " + std::to_string(length) +
                        " bytes, the file holds " + std::to_string(available) + " from its start");
    char end[4] = {};
    const bool ok = ::fseeko(file, static_cast<off_t>(start + length - 4), SEEK_SET) == 0 &&
                    std::fread(end, 1, 4, file) == 4 && std::memcmp(end, "7777", 4) == 0;
    if (!ok)
      refuse(where, "the edition 1 message" + at + " of " + std::to_string(length) +
                        " bytes does not end with '7777'");
    offset = start + length;
    return true;
  }
  if (edition != 2)
    refuse(where, "GRIB edition " + std::to_string(edition) + at + ", edition 2 expected");
  const std::uint64_t length = big_endian(&head[8], 8);
  if (length < 16 + 4 || length > available)
    refuse(where, "the message" + at + " claims " + std::to_string(length) +
                      " bytes, at least 20 and at most the " + std::to_string(available) +
                      " the file holds from its start expected");
  out.bytes.resize(length);
  std::memcpy(out.bytes.data(), head.data(), head.size());
  const std::size_t body = static_cast<std::size_t>(length - head.size());
  if (std::fread(out.bytes.data() + head.size(), 1, body, file) != body)
    refuse(where, "the file ends inside the message" + at);
  offset = start + length;
  return true;
}

void check_grib2_message(std::span<const std::uint8_t> m, const std::string& where) {
  if (m.size() < 20 || std::memcmp(m.data(), "GRIB", 4) != 0 || m[7] != 2 ||
      big_endian(&m[8], 8) != m.size())
    refuse(where, "not a whole GRIB2 message (indicator section and total length)");
  if (std::memcmp(&m[m.size() - 4], "7777", 4) != 0)
    refuse(where, "the message does not end with '7777' (end section) at its total length " +
                      std::to_string(m.size()));

  // After each section, the sections that may follow it (-1: none); the end only after 7.
  static constexpr std::array<std::array<int, 3>, 8> next = {{
      {1, -1, -1},  // after section 0
      {2, 3, -1},   // 1
      {3, -1, -1},  // 2
      {4, -1, -1},  // 3
      {5, -1, -1},  // 4
      {6, -1, -1},  // 5
      {7, -1, -1},  // 6
      {2, 3, 4},    // 7 (another field), or the end
  }};
  const std::uint64_t end = m.size() - 4;
  std::uint64_t pos = 16;
  int last = 0;
  std::optional<Grid> grid;
  std::optional<Representation> representation;
  std::optional<std::uint64_t> present;        // values the current bitmap (or grid) marks
  std::optional<std::uint64_t> bitmap_values;  // set bits of the message's last own bitmap
  while (pos < end) {
    const auto at = " at byte " + std::to_string(pos);
    if (end - pos < 5)
      refuse(where, std::to_string(end - pos) + " bytes" + at +
                        " before '7777', where a section (4-byte length, number) was expected");
    const std::uint64_t length = big_endian(&m[pos], 4);
    const int number = m[pos + 4];
    if (length < 5 || length > end - pos)
      refuse(where, "the section" + at + " (number " + std::to_string(number) + ") claims " +
                        std::to_string(length) + " bytes, at least 5 and at most the " +
                        std::to_string(end - pos) + " before '7777' expected");
    const auto& allowed = next[static_cast<std::size_t>(last)];
    if (number != allowed[0] && number != allowed[1] && number != allowed[2]) {
      std::string expected;
      for (int a : allowed) {
        if (a < 0) continue;
        expected += (expected.empty() ? "" : " or ") + std::to_string(a);
      }
      refuse(where, sec(number) + at + " after section " + std::to_string(last) + ", section " +
                        expected + " expected");
    }
    const auto s = m.subspan(pos, length);
    switch (number) {
      case 1:
        if (length < 21)
          refuse(where, sec(1) + " has " + std::to_string(length) + " bytes, at least 21 expected");
        break;
      case 3:
        grid.emplace();
        check_grid(s, *grid, where);
        bitmap_values.reset();  // a previous bitmap belongs to the previous grid
        break;
      case 4: check_product(s, where); break;
      case 5:
        representation.emplace();
        check_representation(s, *grid, *representation, where);
        break;
      case 6: {
        if (length < 6) refuse(where, sec(6) + " has 5 bytes, at least 6 expected");
        const int indicator = s[5];
        if (indicator == 255) {
          present = grid->points;
        } else if (indicator == 254) {
          if (!bitmap_values)
            refuse(where, "bitmap indicator 254 (the previous bitmap) with no bitmap before it");
          present = bitmap_values;
        } else if (indicator == 0) {
          const std::uint64_t need = octets_for_bits(grid->points);
          if (length - 6 < need)
            refuse(where, "the bitmap holds " + std::to_string(length - 6) + " bytes, the grid's " +
                              std::to_string(grid->points) + " points need " +
                              std::to_string(need));
          std::uint64_t set = 0;
          for (std::uint64_t i = 0; i < grid->points / 8; ++i) set += std::popcount(s[6 + i]);
          if (grid->points % 8 != 0)
            set += std::popcount(
                static_cast<std::uint8_t>(s[6 + grid->points / 8] >> (8 - grid->points % 8)));
          present = bitmap_values = set;
        } else {
          refuse(where, "bitmap indicator " + std::to_string(indicator) +
                            " (a predefined bitmap) is not supported, 0, 254 or 255 expected");
        }
        if (*present != representation->values)
          refuse(where, sec(5) + " counts " + std::to_string(representation->values) +
                            " values, the " + (indicator == 255 ? "grid has " : "bitmap marks ") +
                            std::to_string(*present) + (indicator == 255 ? " points" : " present"));
        break;
      }
      case 7: check_data(s, *representation, where); break;
      default: break;  // section 2, local use: any content
    }
    last = number;
    pos += length;
  }
  if (last != 7)
    refuse(where, "the message ends after section " + std::to_string(last) +
                      ", section 7 (data) expected before '7777'");
}

}  // namespace vertisim::plugins
