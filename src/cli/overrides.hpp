// --set NAME=VALUE: the value read as a data card reads it, the name checked against
// the deck, and the value written into the model before anything runs.
#pragma once

#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "driver/driver.hpp"
#include "sema/model.hpp"

namespace csmp::cli {

struct SetValue {
  std::string name;  ///< upper-cased
  double value = 0;
  std::string text;  ///< the option as given, for messages
};

/// A number as a data card writes it ([+|-] 1, 1.5, .5E-3, 2D0), checked for range.
/// False with `why` ("not a number", or the range error); true with `why` set to a
/// warning for a nonzero literal that reads as 0, else empty.
bool ReadCardNumber(const std::string& text, double& value, std::string& why);

/// Reads each NAME=VALUE with the number syntax of a data card (so "nan", "inf" and
/// hexadecimal are not numbers) and its range check. False after an error (reported).
bool ParseSetValues(const std::vector<std::string>& sets, std::vector<SetValue>& out,
                    DiagnosticSink& diag);

/// Checks every name against the deck (TIMER names as RENAME calls them, PARAM, CONST
/// and INCON values) and TIMER values as a TIMER card is checked, then sets them in
/// every run. A data value replaces the deck's value, a multi-valued list included:
/// the runs the list made become one run. The data values are also returned as the
/// driver's overrides, which make them columns of the output. False after an error.
bool ApplySetValues(sema::Model& model, const std::vector<SetValue>& sets,
                    std::vector<driver::Override>& data, DiagnosticSink& diag);

}  // namespace csmp::cli
