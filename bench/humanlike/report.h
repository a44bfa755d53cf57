// The bench's JSON report (humanlike_bench.cpp builds it) as short Markdown tables.
#pragma once
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace humanlike {

// `sources`: the generated sources' names in the report, in order.
void print_tables(std::ostream& out, const nlohmann::json& report,
                  const std::vector<std::string>& sources);

}  // namespace humanlike
