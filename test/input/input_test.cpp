// The input layer: files that may be hostile are read within limits, and YAML is checked event by
// event before any node is built. Every file reader (scenario, model, waypoints) inherits this.

#include "input/input_error.hpp"
#include "input/machine_memory.hpp"
#include "input/text_file.hpp"
#include "input/yaml_file.hpp"
#include "physics/load_error.hpp"
#include "physics/waypoints_file.hpp"
#include "test/physics/asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <string>

namespace hemuro::input {
namespace {

namespace fs = std::filesystem;
using physics::test::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;

InputError read_error(const fs::path& file, std::uintmax_t max_bytes = 100) {
  try {
    read_text_file(file, max_bytes);
  } catch (const InputError& e) {
    return e;
  }
  throw std::runtime_error(file.string() + " was read without an error");
}

TEST(TextFile, ReadsARegularFileUpToTheLimit) {
  ScratchDir dir;
  const std::string text(100, 'x');
  EXPECT_EQ(read_text_file(dir.write("a.txt", text), 100), text);
  EXPECT_THAT(read_error(dir.write("b.txt", text + "y")).message(), "is 101 bytes; the limit is 100 bytes");
}

TEST(TextFile, NamesWhatIsNotARegularFile) {
  ScratchDir dir;
  EXPECT_EQ(read_error(dir.path() / "missing.yaml").message(), "no such file");
  EXPECT_EQ(read_error(dir.path() / "missing" / "deeper.yaml").message(), "no such file");
  EXPECT_EQ(read_error(dir.path()).message(), "is a directory, not a file");
  EXPECT_EQ(read_error("/dev/null").message(), "is a character device, not a file");
  const fs::path fifo = dir.path() / "fifo.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(read_error(fifo).message(), "is a pipe (FIFO), not a file") << "and reading it does not block";
  fs::create_symlink("loop.yaml", dir.path() / "loop.yaml");
  const auto loop = read_error(dir.path() / "loop.yaml");
  EXPECT_EQ(loop.file(), (dir.path() / "loop.yaml").string());
  EXPECT_THAT(loop.message(), HasSubstr("Too many levels of symbolic links"));
}

TEST(Utf8, FindsTheFirstInvalidSequence) {
  EXPECT_EQ(invalid_utf8_at("plain ascii"), std::string_view::npos);
  EXPECT_EQ(invalid_utf8_at("gr\xC3\xBC\xC3\x9F \xE2\x82\xAC \xF0\x9F\xA4\x96"), std::string_view::npos);
  EXPECT_EQ(invalid_utf8_at("ab\xFF"), 2u);
  EXPECT_EQ(invalid_utf8_at("a\xC0\x80"), 1u) << "overlong NUL";
  EXPECT_EQ(invalid_utf8_at("a\xED\xA0\x80"), 1u) << "a surrogate";
  EXPECT_EQ(invalid_utf8_at("\xF4\x90\x80\x80"), 0u) << "past U+10FFFF";
  EXPECT_EQ(invalid_utf8_at("abc\xE2\x82"), 3u) << "cut short";
  EXPECT_EQ(invalid_utf8_at("\xE2(\xA1"), 0u) << "a bad continuation";
}

TEST(Printable, EscapesControlCharactersAndCutsLongText) {
  EXPECT_EQ(printable("R\x1B[2J\n"), "R\\x1B[2J\\x0A");
  EXPECT_EQ(printable(std::string(100, 'a'), 10), std::string(10, 'a') + "...");
  EXPECT_EQ(printable("caf\xC3\xA9"), "caf\xC3\xA9");
}

InputError yaml_error(const std::string& text, const YamlLimits& limits = {}) {
  try {
    load_yaml_text(text, "f.yaml", limits);
  } catch (const InputError& e) {
    return e;
  }
  throw std::runtime_error("no error for:\n" + text);
}

TEST(YamlGuard, DuplicateKeysNameBothLinesAndTheEntry) {
  const auto e = yaml_error("a:\n  b:\n    - {c: 1}\n    - {c: 2,\n       c: 3}\n");
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.entry(), "a.b[1].c");
  EXPECT_EQ(e.message(), "duplicate key 'c', at lines 4 and 5");
  EXPECT_EQ(std::string{e.what()}, "f.yaml:5: a.b[1].c: duplicate key 'c', at lines 4 and 5");
  EXPECT_NO_THROW(load_yaml_text("a: {c: 1}\nb: {c: 1}\n", "f.yaml")) << "the same key in two maps";
}

TEST(YamlGuard, KeysAreText) {
  EXPECT_EQ(yaml_error("? [a, b]\n: 1\n").message(), "a key must be text, not a map or a list");
  EXPECT_EQ(yaml_error("x: &k key\n*k : 1\n").message(), "a key must be text, not the alias *k");
  EXPECT_EQ(yaml_error("~: 1\n").message(), "a key must be text, not empty or null");
}

TEST(YamlGuard, DepthIsLimitedAtTheLimitExactly) {
  YamlLimits limits;
  limits.max_depth = 4;
  EXPECT_NO_THROW(load_yaml_text("a: [[[1]]]\n", "f.yaml", limits)) << "map + 3 lists = 4 levels";
  const auto e = yaml_error("a: [[[[1]]]]\n", limits);
  EXPECT_EQ(e.entry(), "a[0][0][0]") << "the list that is one level too deep";
  EXPECT_EQ(e.message(), "maps and lists nested more than 4 levels deep; that is the limit");
}

TEST(YamlGuard, NodesAreCountedWithWhatAliasesRepeat) {
  YamlLimits limits;
  limits.max_nodes = 20;
  limits.nodes_per_byte = 0;  // else this file of 37 bytes could hold 37
  // root map 1, a 1 + list 1 + 3 items, b 1 + list 1 + alias 5 (list and 3 items... and itself) = 8 + 7.
  const std::string fits = "a: &x [1, 2, 3]\nb: [*x]\n";
  EXPECT_NO_THROW(load_yaml_text(fits, "f.yaml", limits));
  const auto e = yaml_error(fits + "c: [*x, *x]\n", limits);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.message(), "more than 20 YAML nodes (the alias *x repeats 4); that is the limit");
}

TEST(YamlGuard, AliasesIntoTheirOwnNodeAreCycles) {
  const auto e = yaml_error("a: &x [1, *x]\n");
  EXPECT_EQ(e.entry(), "a[1]");
  EXPECT_EQ(e.message(), "the alias *x is part of the node it names (a cycle)");
}

TEST(YamlGuard, OneDocumentOfPrintableText) {
  EXPECT_EQ(yaml_error("a: 1\n---\nb: 2\n").message(), "holds a second YAML document (a file holds one)");
  const auto control = yaml_error("a: 1\nb: x\x1B[2J\n");
  EXPECT_EQ(control.line(), 2);
  EXPECT_EQ(control.message(), "holds a control character (0x1B) at column 5");
  EXPECT_EQ(yaml_error(std::string("a: 1\0", 5)).message(), "holds a control character (0x00) at column 5");
  EXPECT_THAT(yaml_error("\xFF\xFE" "a: 1\n").message(), HasSubstr("UTF-16 byte order mark"));
  const auto utf8 = yaml_error("robots:\n  - {name: R\xFF}\n");
  EXPECT_EQ(utf8.line(), 2);
  EXPECT_EQ(utf8.entry(), "robots[0].name");
  EXPECT_EQ(utf8.message(), "the value is not UTF-8 text");
  EXPECT_EQ(yaml_error("name: \"R\\uD800\"\n").message(), "not valid YAML: invalid unicode: 55296") << "yaml-cpp's own check";
}

TEST(YamlGuard, ASyntaxErrorWinsOverAProblemSeenBeforeIt) {
  const auto e = yaml_error("a: 1\na: 2\nb: [1, 2\n");
  EXPECT_THAT(e.message(), HasSubstr("not valid YAML"));
}

TEST(YamlGuard, TheParserReadsAheadOnlySoFar) {
  YamlLimits limits;
  limits.max_look_ahead = 10000;
  EXPECT_NO_THROW(load_yaml_text("a: \"" + std::string(9000, 'x') + "\"\n", "f.yaml", limits));
  const auto string = yaml_error("a: 1\nb: \"" + std::string(20000, 'x') + "\"\n", limits);
  EXPECT_EQ(string.entry(), "b");
  EXPECT_EQ(string.line(), 2);
  EXPECT_THAT(string.message(), HasSubstr("more than 10000 bytes follow without a complete value"));
  std::string flat = "a: [[";
  for (int i = 0; i < 5000; ++i) flat += "1, ";
  const auto nested = yaml_error(flat + "1]]\n", limits);
  EXPECT_EQ(nested.entry(), "a");
  EXPECT_THAT(nested.message(), HasSubstr("a flow list or map opening another that long"));
  std::string fine = "a: [";
  for (int i = 0; i < 5000; ++i) fine += "[1], ";
  EXPECT_NO_THROW(load_yaml_text(fine + "1]\n", "f.yaml", limits)) << "a long flat list of short lists";
}

TEST(YamlGuard, SizeIsCheckedBeforeParsing) {
  YamlLimits limits;
  limits.max_bytes = 10;
  EXPECT_EQ(yaml_error("a: [1, 2, 3, 4]\n", limits).message(), "is 16 bytes; the limit is 10 bytes");
}

physics::LoadError waypoints_error(const fs::path& file) {
  try {
    physics::load_waypoints(file);
  } catch (const physics::LoadError& e) {
    return e;
  }
  throw std::runtime_error(file.string() + " loaded");
}

TEST(EveryReaderInheritsTheLimits, WaypointsFiles) {
  ScratchDir dir;
  std::string laughs = "waypoints: {}\nl0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i < 10; ++i) {
    laughs += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) laughs += (k ? ", *l" : "*l") + std::to_string(i - 1);
    laughs += "]\n";
  }
  EXPECT_THAT(waypoints_error(dir.write("bomb.yaml", laughs)).message(), HasSubstr("more than 250000 YAML nodes"));
  const auto dup = waypoints_error(dir.write("dup.yaml", "waypoints:\n  Dock: [0, 0, 0]\n  Dock: [1, 1, 1]\n"));
  EXPECT_EQ(dup.element(), "waypoints/Dock");
  EXPECT_THAT(dup.message(), HasSubstr("duplicate key 'Dock', at lines 2 and 3"));
  const fs::path huge = dir.write("big.yaml", "waypoints: {}\n#");
  fs::resize_file(huge, 1ull << 40);  // sparse: refused by its size before a byte is read
  EXPECT_THAT(waypoints_error(huge).message(),
              AllOf(HasSubstr("is 1099511627776 bytes; the limit is"), HasSubstr("this process may use")));
}

TEST(YamlGuard, NodesAreBoundedByTheFilesSizeAndTheMemoryTheyWouldTake) {
  std::string list = "a: [";
  for (int i = 0; i < 300000; ++i) list += "1,";
  list += "1]\n";
  EXPECT_NO_THROW(load_yaml_text(list, "f.yaml")) << "300,001 nodes in 600 KB: within the file's size";
  YamlLimits small_machine;
  small_machine.memory = 64u << 20;
  EXPECT_THAT(yaml_error(list, small_machine).message(),
              AllOf(HasSubstr("more than 131072 YAML nodes: read, they would take more than the 64 MB this process may use"),
                    HasSubstr("512 bytes a node")));
}

TEST(MachineMemory, TheSmallestOfTheMachineTheCgroupAndTheAddressSpaceLimit) {
  const std::string meminfo = "MemTotal:       16000000 kB\nMemFree:  100 kB\nMemAvailable:   12000000 kB\n";
  const std::string limits = "Limit                     Soft Limit           Hard Limit           Units\n"
                             "Max address space         1073741824           unlimited            bytes\n";
  const std::string status = "VmPeak:   300000 kB\nVmSize:   262144 kB\n";
  const auto plain = parse_machine_memory(meminfo, "", "", "", "");
  EXPECT_EQ(plain.total, 16000000ull * 1024);
  EXPECT_EQ(plain.available, 12000000ull * 1024);
  EXPECT_EQ(plain.limit, plain.total);
  EXPECT_EQ(plain.limited_by, "this machine's memory (MemTotal)");
  const auto cgroup = parse_machine_memory(meminfo, "4294967296\n", "1073741824\n", "", "");
  EXPECT_EQ(cgroup.limit, 3ull << 30);
  EXPECT_EQ(parse_machine_memory(meminfo, "max\n", "5", "", "").limit, plain.total) << "no cgroup bound";
  const auto ulimit = parse_machine_memory(meminfo, "", "", limits, status);
  EXPECT_EQ(ulimit.limit, (1ull << 30) - (256ull << 20)) << "the address space less what is mapped";
  EXPECT_THAT(ulimit.limited_by, HasSubstr("ulimit -v"));
  EXPECT_EQ(parse_machine_memory("", "", "", "", "").limit, 0u) << "unknown: no bound";
  EXPECT_EQ(show_bytes(1536.0 * 1024 * 1024), "1.5 GB");
  EXPECT_EQ(show_bytes(12.0 * 1024), "12 KB");
}

} // namespace
} // namespace hemuro::input
