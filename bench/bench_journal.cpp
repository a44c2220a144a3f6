// Durable files: what a journal record costs to append, what reading back a damaged journal costs (the
// damaged file kept aside, the intact records written in its place), and what a run's durable outputs
// cost it (journals, the history written through as it is recorded, the checked output files) against
// the same run without an output folder. One figure per line: `name value unit`.

#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "storage/journal.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace hemuro;
namespace fs = std::filesystem;
using wall = std::chrono::steady_clock;

namespace {

double since(wall::time_point t) { return std::chrono::duration<double>(wall::now() - t).count(); }

} // namespace

int main() {
  const fs::path dir = fs::temp_directory_path() / ("hemuro_bench_journal_" + std::to_string(getpid()));
  fs::remove_all(dir);
  constexpr int records = 20000;
  const std::string record(150, 'r');  // about an owner's fact
  {
    auto j = storage::file_journals(dir, {false})->open("owner");
    const auto t = wall::now();
    for (int i = 0; i < records; ++i) j->append(record, false);
    std::printf("journal_append %.2f us\n", 1e6 * since(t) / records);
  }
  {
    auto j = storage::file_journals(dir, {false})->open("owner");
    const auto t = wall::now();
    const auto read = j->recover();
    std::printf("journal_read_%d_records %.2f ms\n", records, 1e3 * since(t));
    if (read.records.size() != static_cast<std::size_t>(records)) return 1;
  }
  {
    std::fstream f(dir / "owner.journal", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(dir / "owner.journal") / 2));
    f.put('#');
  }
  {
    auto j = storage::file_journals(dir, {false})->open("owner");
    const auto t = wall::now();
    const auto read = j->recover();
    std::printf("journal_recover_%d_records_one_damaged %.2f ms\n", records, 1e3 * since(t));
    if (read.damage.size() != 1 || read.kept_aside.empty()) return 1;
  }
  const auto run = runtime::prepare_run(std::string{HEMURO_SOURCE_DIR} + "/scenarios/hospital.yaml");
  for (const bool outputs : {false, true}) {
    double best = 1e9;
    for (int i = 0; i < 5; ++i) {
      runtime::RunOptions o;
      if (outputs) o.out_dir = dir / ("run" + std::to_string(i));
      o.journal_sync = false;
      const auto t = wall::now();
      runtime::run_scenario(run, o);
      best = std::min(best, since(t));
    }
    std::printf("hospital_run_%s %.1f ms\n", outputs ? "with_outputs" : "without_outputs", 1e3 * best);
  }
  fs::remove_all(dir);
  return 0;
}
