// csmp's --format json read back as a compare::Listing, so that a JSON
// expected file is compared by the same rules as a table or CSV
// (docs/regression.md). Numbers count as CSV numbers do (kCsvDigits).
#pragma once

#include <optional>
#include <string>

#include "base/diagnostics.hpp"
#include "compare/listing.hpp"

namespace csmp::cli {

/// `text` is the content of file `file` of the caller's SourceSet. nullopt,
/// with a located error in diag, when the text is not csmp's JSON.
std::optional<compare::Listing> ReadJsonListing(const std::string& text, uint32_t file,
                                                DiagnosticSink& diag);

}  // namespace csmp::cli
