// Fuzz target: a results database file, opened read-only as `report` and `merge` do (every row
// read and checked), then read-write as `batch` does (created tables, migration, integrity).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "results/database.h"
#include "workspace.h"

namespace {

/// Writes the input as a database file with no WAL or shared-memory file beside it.
std::string database_file(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = scout::fuzz::workspace() / "fuzz.db";
  for (const char* suffix : {"-wal", "-shm", "-journal"}) {
    std::filesystem::remove(path.string() + suffix);
  }
  scout::fuzz::write_input(path, data, size);
  return path.string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace scout;
  std::string path = database_file(data, size);
  try {
    results::ResultsDb db(path, results::ResultsDb::Mode::read_only);
    (void)db.meta();
    (void)db.suites();
    (void)db.count();
    (void)db.rows();
  } catch (const io::InputError&) {
  }
  path = database_file(data, size);
  try {
    results::ResultsDb db(path, results::ResultsDb::Mode::create);
    if (!db.damage()) {
      (void)db.meta();
      (void)db.count();
    }
  } catch (const io::InputError&) {
  }
  return 0;
}
