// RFC 4180 fields of one CSV line (the quoting sim_node's files use) and the quoting back.
#pragma once

#include <string>
#include <vector>

namespace ves::campaign {

// Splits one line (without its newline; a trailing '\r' is dropped) into fields; "..." fields
// may hold commas and "" for a quote.
std::vector<std::string> split_csv_line(const std::string& line);

// The field as written to a CSV file: quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& text);

}  // namespace ves::campaign
