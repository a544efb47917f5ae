#include "vertisim/sdk/network.hpp"

namespace vertisim::sdk {

int find_vertiport(const NetworkInfo& network, std::string_view id) {
  for (std::size_t i = 0; i < network.vertiports.size(); ++i)
    if (network.vertiports[i].id == id) return static_cast<int>(i);
  return -1;
}

int require_vertiport(const NetworkInfo& network, std::string_view id, const SourceMark& where,
                      const std::string& key_path) {
  const int index = find_vertiport(network, id);
  if (index >= 0) return index;
  std::vector<std::string> ids;
  std::string known;
  for (const VertiportInfo& v : network.vertiports) {
    ids.push_back(v.id);
    known += (known.empty() ? "" : ", ") + v.id;
  }
  std::string hint;
  if (const auto guess = id.size() <= 120 ? closest_match(id, ids) : std::nullopt)
    hint = "did you mean '" + *guess + "'? ";
  hint += ids.empty() ? "(there are no vertiports)" : "(vertiports: " + known + ")";
  // A huge id (a bad data file) is quoted clipped: the message stays one short line.
  const std::string shown = id.size() > 120 ? std::string(id.substr(0, 120)) + "... (" +
                                                  std::to_string(id.size()) + " characters)"
                                            : std::string(id);
  throw ParamError(where, key_path, "unknown vertiport '" + shown + "'", hint);
}

}  // namespace vertisim::sdk
