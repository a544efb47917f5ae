#pragma once
// wind.grib2's own look at a file's GRIB messages before ecCodes decodes them.
//
// ecCodes (2.28) trusts the lengths and counts a message declares: reading a file, it mallocs the
// total length the indicator section claims and copies the 16-byte indicator section into it, a
// heap overflow for a claimed length under 16 (and a huge allocation for a huge one); decoding,
// it reads data and bitmap bits by the counts of sections 3, 5 and 6. So the reader cuts the file
// into messages itself (read_grib_message) and hands ecCodes only edition 2 messages whose
// structure holds together (check_grib2_message):
//   - section 0: "GRIB", edition 2, a total length of at least 16 + 4 bytes that fits the file;
//   - sections 1 to 7 in the order GRIB2 allows (1, [2], 3, 4, 5, 6, 7, then again from 2, 3 or
//     4 for further fields), each 4-byte length at least 5 and inside the message, and the
//     lengths adding up exactly to the "7777" that ends it;
//   - each section long enough for its template; templates: grids 3.0, 3.1, 3.10, 3.20, 3.30,
//     3.40 (no predefined or quasi-regular grids; Mercator and Lambert on a sphere only, and
//     Mercator's latitudes within (-90, 90) on a radius above 0, since ecCodes frees their
//     coordinates twice when its inverse projection fails), products 4.0, 4.1, 4.8, data
//     representations 5.0 (simple), 5.2 and 5.3 (complex packing; not 5.40, JPEG 2000, whose
//     decoder in ecCodes writes past the values for a code stream declaring a larger image);
//   - Ni x Nj equal to the number of data points, at most kMaxGrib2Points; a Gaussian grid's N
//     from 1 to 8000 and at least Nj / 2 (ecCodes allocates 2 N latitudes in an int);
//   - section 5's number of values equal to the points the bitmap marks present (all points
//     without a bitmap), the bitmap (own, or a previous one of the message) covering the grid;
//   - section 7 holding the bits section 5 describes: number of values x bits per value for
//     simple packing; for complex packing the descriptors, group references, widths, lengths
//     and the groups' bits, with the group lengths adding up to the number of values.
// Every refusal is a std::runtime_error("<where>: <what was expected, what was found>").

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace vertisim::plugins {

// A grid larger than this is refused: the reader holds several copies of it (latitudes,
// longitudes, values), and a hostile constant field claims billions of points in a few bytes.
inline constexpr std::uint64_t kMaxGrib2Points = 20'000'000;

struct GribMessage {
  int edition = 0;                  // 1 or 2
  std::uint64_t offset = 0;         // of its "GRIB" in the file
  std::vector<std::uint8_t> bytes;  // edition 2: the whole message; edition 1: left empty
};

// Reads the next message of `file` (`file_size` bytes long, read from byte `offset` on, which
// is advanced past the message) into `out`. Bytes before a "GRIB" are skipped, as ecCodes skips
// them; false when no "GRIB" remains. Edition 1 messages are skipped by their length (the
// reader takes edition 2 only) and returned without bytes. Throws std::runtime_error("<where>:
// ...") for a truncated indicator section, another edition, or a total length that does not
// fit the file.
bool read_grib_message(std::FILE* file, std::uint64_t file_size, std::uint64_t& offset,
                       GribMessage& out, const std::string& where);

// Checks the structure of one whole edition 2 message as listed above.
void check_grib2_message(std::span<const std::uint8_t> message, const std::string& where);

}  // namespace vertisim::plugins
