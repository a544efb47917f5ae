#pragma once
// One CoinMessageHandler that routes every Cbc, Clp, Cgl and Osi message of a solve into the
// project's logger (sdk::Log). Pass the same handler to the CbcModel and to the
// OsiClpSolverInterface (which hands it on to ClpSimplex); copies made inside CBC (clone())
// keep writing to the same sink.
//
// Severity mapping: CBC's 'I' (information) lines go to `info_level` (debug by default, so that
// a solve log does not flood the host's info stream), 'W' to warn, 'E' and 'S' to error.

#include <string>

#include "CoinMessageHandler.hpp"
#include "vertisim/sdk/log.hpp"

namespace vertisim::plugins::planner {

class CbcLogHandler final : public CoinMessageHandler {
 public:
  explicit CbcLogHandler(sdk::Log log, sdk::LogLevel info_level = sdk::LogLevel::debug);

  int print() override;
  CoinMessageHandler* clone() const override;

  // Lines routed so far (all copies share no counter: this one counts its own).
  long lines() const { return lines_; }

 private:
  sdk::Log log_;
  sdk::LogLevel info_level_;
  long lines_ = 0;
};

}  // namespace vertisim::plugins::planner
