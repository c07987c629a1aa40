#pragma once
// How every `rhap bench …` command prints its report: indented JSON (the suite's to_json) with
// --json, else the suite's text table (format_table). Returns the exit code 0.
#include <iostream>

namespace rhap::cli {

template <typename Report>
int print_report(const Report& report, bool json) {
  if (json) {
    std::cout << to_json(report).dump(2) << "\n";
  } else {
    std::cout << format_table(report);
  }
  return 0;
}

}  // namespace rhap::cli
