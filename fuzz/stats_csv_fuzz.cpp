// Fuzz target: a statistics table as `scout rank --stats` reads it (report::parse_stats_csv),
// then ranked.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/error.h"
#include "report/stats_csv.h"
#include "stats/ranking.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace scout;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)stats::rank(report::parse_stats_csv(text, "fuzz.csv"));
  } catch (const io::InputError&) {
  }
  return 0;
}
