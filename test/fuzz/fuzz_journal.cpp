// libFuzzer target: a mission owner's journal, damaged. The input is either a whole journal file
// (first byte 'F') or edits of the reference journal (3 bytes each: offset high, offset low, a byte
// to XOR there; an odd first byte also cuts the file short): read, replayed, and its book restored
// (journal_restore.hpp): no crash, and no mission that may be running offered again.

#include "journal_restore.hpp"

#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto ref = hemuro::fuzz::reference_journal();
  std::string bytes;
  if (size > 0 && data[0] == 'F') {
    bytes.assign(reinterpret_cast<const char*>(data) + 1, size - 1);
  } else {
    bytes = ref.bytes;
    for (std::size_t i = 1; i + 2 < size; i += 3) {
      const std::size_t at = ((std::size_t{data[i]} << 8) | data[i + 1]) % bytes.size();
      bytes[at] = static_cast<char>(bytes[at] ^ data[i + 2]);
    }
    if (size > 1 && (data[0] & 1)) bytes.resize(bytes.size() - data[1] % bytes.size());
  }
  if (const auto wrong = hemuro::fuzz::check_restore(bytes, ref)) {
    std::fprintf(stderr, "fuzz_journal: %s\n", wrong->c_str());
    std::abort();
  }
  return 0;
}
