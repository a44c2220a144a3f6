// Each construct of xacro 1.14 that hemuro expands, on small documents: what xacro would write for
// it, and the error naming the construct, the file and the line where xacro would fail or where
// hemuro does not support it.

#include "physics/load_error.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/xacro.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <tinyxml.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace hemuro::physics {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr const char* open_robot = "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"t\">\n";

class Xacro : public ::testing::Test {
protected:
  fs::path write(const std::string& name, const std::string& body) { return dir.write(name, open_robot + body + "\n</robot>\n"); }

  std::string expand(const std::string& body, const XacroOptions& options = {}) {
    return expand_xacro(write("robot.urdf.xacro", body), options).xml;
  }

  // The `name` attributes of the expanded document's top-level elements.
  std::vector<std::string> names(const std::string& body, const XacroOptions& options = {}) {
    TiXmlDocument doc;
    doc.Parse(expand(body, options).c_str());
    std::vector<std::string> out;
    for (const TiXmlElement* e = doc.RootElement()->FirstChildElement(); e; e = e->NextSiblingElement())
      out.push_back(e->Attribute("name") ? e->Attribute("name") : "<" + e->ValueStr() + ">");
    return out;
  }

  // What ${expression} writes into an attribute, after `before` (properties, macros).
  std::string value(const std::string& expression, const std::string& before = "") {
    const auto n = names(before + "<v name=\"${" + expression + "}\"/>");
    return n.empty() ? "" : n.back();
  }

  // The LoadError of expanding `body`; its message.
  std::string error(const std::string& body, const XacroOptions& options = {}) {
    try {
      expand(body, options);
    } catch (const LoadError& e) {
      return e.what();
    }
    return "(no error)";
  }

  test::ScratchDir dir;
};

// -- properties --

TEST_F(Xacro, PropertiesAreTypedAsXacroTypesThem) {
  const std::string props = "<xacro:property name=\"i\" value=\"3\"/><xacro:property name=\"f\" value=\"0.5\"/>"
                            "<xacro:property name=\"b\" value=\"true\"/><xacro:property name=\"s\" value=\"left_wheel\"/>"
                            "<xacro:property name=\"q\" value=\"'007'\"/><xacro:property name=\"n\" value=\"1_000\"/>"
                            "<xacro:property name=\"k\" value=\"'007'\" lazy_eval=\"false\"/>";
  EXPECT_EQ(value("i * 2", props), "6");
  EXPECT_EQ(value("f * 2", props), "1.0");
  EXPECT_EQ(value("b", props), "True");
  EXPECT_EQ(value("s + '_link'", props), "left_wheel_link");
  EXPECT_EQ(value("q", props), "7") << "xacro loses the quotes when it evaluates a lazy property";
  EXPECT_EQ(value("k", props), "007");
  EXPECT_EQ(value("n", props), "1_000") << "text with '_' stays text";
}

TEST_F(Xacro, PropertiesAreEvaluatedLazilyUnlessAskedNotTo) {
  EXPECT_EQ(value("a", "<xacro:property name=\"a\" value=\"${b * 2}\"/><xacro:property name=\"b\" value=\"4\"/>"), "8");
  EXPECT_EQ(value("a", "<xacro:property name=\"b\" value=\"4\"/><xacro:property name=\"a\" value=\"${b * 2}\" lazy_eval=\"false\"/>"
                       "<xacro:property name=\"b\" value=\"5\"/>"),
            "8");
  EXPECT_THAT(error("<xacro:property name=\"a\" value=\"${b}\"/><xacro:property name=\"b\" value=\"${a}\"/><l name=\"${a}\"/>"),
              HasSubstr("line 2, property 'a': circular variable definition: a -> b -> a"));
}

TEST_F(Xacro, PropertyDefaultRemoveAndGlobalScope) {
  EXPECT_EQ(value("w", "<xacro:property name=\"w\" default=\"1\"/><xacro:property name=\"w\" default=\"2\"/>"), "1");
  EXPECT_THAT(error("<xacro:property name=\"w\" value=\"1\"/><xacro:property name=\"w\" remove=\"true\"/><l name=\"${w}\"/>"),
              HasSubstr("name 'w' is not defined"));
  EXPECT_EQ(value("g", "<xacro:macro name=\"m\"><xacro:property name=\"g\" value=\"7\" scope=\"global\"/></xacro:macro><xacro:m/>"),
            "7");
  EXPECT_THAT(error("<xacro:property name=\"1x\" value=\"1\"/>"),
              HasSubstr("line 2, <xacro:property name=\"1x\">: Property names must be valid python identifiers: 1x"));
  EXPECT_THAT(error("<xacro:property name=\"x\" value=\"1\" default=\"2\"/>"), HasSubstr("mutually exclusive"));
}

TEST_F(Xacro, PropertyBlocksInsertTheirContent) {
  EXPECT_THAT(names("<xacro:property name=\"pair\"><a name=\"one\"/><b name=\"two\"/></xacro:property>"
                    "<xacro:insert_block name=\"pair\"/><xacro:insert_block name=\"pair\"/>"),
              ElementsAre("one", "two", "one", "two"));
  EXPECT_THAT(error("<xacro:insert_block name=\"nothing\"/>"),
              HasSubstr("line 2, <xacro:insert_block name=\"nothing\">: Undefined block \"nothing\""));
}

// -- expressions --

TEST_F(Xacro, ArithmeticIsPythons) {
  EXPECT_EQ(value("1/2"), "0.5");
  EXPECT_EQ(value("4/2"), "2.0");
  EXPECT_EQ(value("7//2"), "3");
  EXPECT_EQ(value("-7//2"), "-4");
  EXPECT_EQ(value("-7%3"), "2");
  EXPECT_EQ(value("2**10"), "1024");
  EXPECT_EQ(value("2**-1"), "0.5");
  EXPECT_EQ(value("0.1+0.2"), "0.30000000000000004");
  EXPECT_EQ(value("1e-5"), "1e-05");
  EXPECT_EQ(value("1e16"), "1e+16");
  EXPECT_EQ(value("3*0.1"), "0.30000000000000004");
  EXPECT_EQ(value("(1 + 2) * 3 - -1"), "10");
  EXPECT_EQ(value("True + 1"), "2");
  EXPECT_EQ(value("'ab' * 3"), "ababab");
  EXPECT_THAT(error("<l name=\"${1/0}\"/>"), HasSubstr("line 2, ${1/0}: ZeroDivisionError: division by zero"));
}

TEST_F(Xacro, MathFunctionsAndConstants) {
  EXPECT_EQ(value("pi"), "3.141592653589793");
  EXPECT_EQ(value("pi/2"), "1.5707963267948966");
  EXPECT_EQ(value("radians(180)"), "3.141592653589793");
  EXPECT_EQ(value("degrees(pi)"), "180.0");
  EXPECT_EQ(value("sin(pi/6)"), "0.49999999999999994");
  EXPECT_EQ(value("cos(0)"), "1.0");
  EXPECT_EQ(value("sqrt(2)"), "1.4142135623730951");
  EXPECT_EQ(value("math.sqrt(16)"), "4.0");
  EXPECT_EQ(value("atan2(1, 1)"), "0.7853981633974483");
  EXPECT_EQ(value("floor(2.7)"), "2");
  EXPECT_EQ(value("ceil(2.1)"), "3");
  EXPECT_EQ(value("fabs(-2)"), "2.0");
  EXPECT_EQ(value("python.abs(-2)"), "2");
  EXPECT_EQ(value("round(2.5)"), "2");
  EXPECT_EQ(value("round(3.5)"), "4");
  EXPECT_EQ(value("round(2.675, 2)"), "2.67");
  EXPECT_EQ(value("int('12') + int(2.9)"), "14");
  EXPECT_EQ(value("float('1.5e3')"), "1500.0");
  EXPECT_EQ(value("str(0.5) + 'm'"), "0.5m");
  EXPECT_EQ(value("len('wheel')"), "5");
  EXPECT_EQ(value("max(1, 2.5, 2)"), "2.5");
  EXPECT_EQ(value("min(3, 1)"), "1");
  EXPECT_THAT(error("<l name=\"${sqrt(-1)}\"/>"), HasSubstr("math domain error"));
  EXPECT_THAT(error("<l name=\"${abs(-1)}\"/>"), HasSubstr("name 'abs' is not defined")) << "xacro 1.14 has python.abs only";
}

TEST_F(Xacro, ComparisonsAndBooleans) {
  EXPECT_EQ(value("1 < 2 < 3"), "True");
  EXPECT_EQ(value("1 < 3 < 2"), "False");
  EXPECT_EQ(value("2 == 2.0"), "True");
  EXPECT_EQ(value("'a' != 'b'"), "True");
  EXPECT_EQ(value("1 == 'a'"), "False");
  EXPECT_EQ(value("True and not False"), "True");
  EXPECT_EQ(value("0 or 'fallback'"), "fallback");
  EXPECT_EQ(value("1 and 0"), "0");
  EXPECT_EQ(value("'left' if 2 > 1 else 'right'"), "left");
  EXPECT_EQ(value("'a' if False else 'b' if False else 'c'"), "c");
  EXPECT_EQ(value("1/0 if False else 3"), "3") << "the branch not taken is not evaluated";
  EXPECT_EQ(value("False and 1/0"), "False");
  EXPECT_EQ(value("'ee' in 'wheel'"), "True");
  EXPECT_THAT(error("<l name=\"${'a' < 1}\"/>"), HasSubstr("'<' not supported between instances of 'str' and 'int'"));
}

TEST_F(Xacro, TextAroundExpressionsAndEscapes) {
  EXPECT_THAT(names("<xacro:property name=\"p\" value=\"r1\"/><a name=\"${p}_base ${1+1}\"/><b name=\"$${p}\"/><c name=\"a$b\"/>"),
              ElementsAre("r1_base 2", "${p}", "a$b"));
  EXPECT_THAT(error("<l name=\"${1 + \"/>"), HasSubstr("line 2, '${1 + ': invalid expression: ${1 +  (a ${ without its })"));
}

TEST_F(Xacro, WhatHemuroDoesNotEvaluateIsNamed) {
  EXPECT_THAT(error("<l name=\"${[1, 2][0]}\"/>"), HasSubstr("line 2, ${[1, 2][0]}: lists and subscripts are not supported"));
  EXPECT_THAT(error("<xacro:property name=\"c\" value=\"${load_yaml('c.yaml')}\"/>\n<l name=\"${c}\"/>"),
              HasSubstr("load_yaml (YAML files) is not supported by hemuro's xacro"));
  EXPECT_THAT(error("\n<l name=\"$(eval 1 + 2)\"/>"), HasSubstr("line 3, $(eval 1 + 2): $(eval ...) is not supported"));
  EXPECT_THAT(error("<l name=\"$(anon n)\"/>"), HasSubstr("$(anon ...) is not supported"));
  EXPECT_THAT(error("<l name=\"${dict(a=1)}\"/>"), HasSubstr("keyword arguments are not supported"));
  EXPECT_THAT(error("<xacro:frobnicate/>"), HasSubstr("line 2, <xacro:frobnicate>: unknown macro name: xacro:frobnicate"));
}

// -- macros --

TEST_F(Xacro, MacroParametersAndDefaults) {
  const std::string macro =
    "<xacro:macro name=\"m\" params=\"a b:=2 c=3 d:='two words' e:=${2*5}\">"
    "<l name=\"${a} ${b} ${c} ${d} ${e}\"/></xacro:macro>";
  EXPECT_THAT(names(macro + "<xacro:m a=\"1\"/><xacro:m a=\"0.5\" b=\"x\" c=\"${1+1}\" d=\"d\" e=\"e\"/>"),
              ElementsAre("1 2 3 two words 10", "0.5 x 2 d e"));
  EXPECT_THAT(error(macro + "\n<xacro:m/>"), HasSubstr("line 3, <xacro:m>: Undefined parameters [a] of macro 'm'"));
  EXPECT_THAT(error(macro + "\n<xacro:m a=\"1\" z=\"2\"/>"), HasSubstr("line 3, <xacro:m>: Invalid parameter \"z\""));
}

TEST_F(Xacro, ForwardedDefaultsTakeTheCallersProperty) {
  const std::string macro = "<xacro:macro name=\"m\" params=\"p:=^ q:=^|fallback\"><l name=\"${p}-${q}\"/></xacro:macro>";
  EXPECT_THAT(names("<xacro:property name=\"p\" value=\"mine\"/>" + macro + "<xacro:m/>"), ElementsAre("mine-fallback"));
  EXPECT_THAT(error(macro + "\n<xacro:m/>"), HasSubstr("line 3, <xacro:m>: Undefined property to forward: p"));
}

TEST_F(Xacro, BlockParametersInsertAnElementOrItsContent) {
  const std::string macro = "<xacro:macro name=\"m\" params=\"*first **rest\"><xacro:insert_block name=\"first\"/>"
                            "<mid name=\"mid\"/><xacro:insert_block name=\"rest\"/></xacro:macro>";
  EXPECT_THAT(names(macro + "<xacro:m><a name=\"one\"/><rest><b name=\"two\"/><c name=\"three\"/></rest></xacro:m>"),
              ElementsAre("one", "mid", "two", "three"));
  EXPECT_THAT(error(macro + "\n<xacro:m><a name=\"one\"/></xacro:m>"), HasSubstr("line 3, <xacro:m>: Not enough blocks"));
  EXPECT_THAT(error(macro + "\n<xacro:m><a/><b/><c/></xacro:m>"), HasSubstr("Unused block \"c\""));
}

TEST_F(Xacro, MacrosSeeTheirScopeAndDefineLocalOnes) {
  EXPECT_THAT(names("<xacro:property name=\"x\" value=\"outer\"/>"
                    "<xacro:macro name=\"m\" params=\"x\"><a name=\"${x}\"/>"
                    "<xacro:macro name=\"inner\"><b name=\"inner-${x}\"/></xacro:macro><xacro:inner/></xacro:macro>"
                    "<xacro:m x=\"param\"/><c name=\"${x}\"/>"),
              ElementsAre("param", "inner-param", "outer"));
  EXPECT_THAT(names("<xacro:macro name=\"m\"><xacro:property name=\"up\" value=\"set\" scope=\"parent\"/></xacro:macro>"
                    "<xacro:m/><a name=\"${up}\"/>"),
              ElementsAre("set"));
}

TEST_F(Xacro, CallElementAndAttribute) {
  EXPECT_THAT(names("<xacro:macro name=\"m_2\" params=\"n\"><a name=\"${n}\"/></xacro:macro>"
                    "<xacro:call macro=\"${'m_' + str(2)}\" n=\"called\"/>"
                    "<xacro:element xacro:name=\"${'li' + 'nk'}\" name=\"renamed\"/>"
                    "<b><xacro:attribute name=\"name\" value=\"${'set' + 'by'}\"/></b>"),
              ElementsAre("called", "renamed", "setby"));
}

TEST_F(Xacro, RunawayMacrosStopWithAClearError) {
  EXPECT_THAT(error("<xacro:macro name=\"m\"><xacro:m/></xacro:macro>\n<xacro:m/>"),
              HasSubstr("macro calls nest more than 200 deep"));
  // Each level doubles: 2^40 elements if nothing stopped it.
  std::string body = "<xacro:macro name=\"l0\"><a/></xacro:macro>";
  for (int i = 1; i <= 40; ++i)
    body += "<xacro:macro name=\"l" + std::to_string(i) + "\"><xacro:l" + std::to_string(i - 1) + "/><xacro:l" +
            std::to_string(i - 1) + "/></xacro:macro>";
  EXPECT_THAT(error(body + "<xacro:l40/>"), HasSubstr("the expansion makes more than 2000000 XML nodes"));
}

// -- conditionals --

TEST_F(Xacro, IfAndUnless) {
  EXPECT_THAT(names("<xacro:if value=\"true\"><a name=\"t\"/></xacro:if><xacro:if value=\"0\"><a name=\"no\"/></xacro:if>"
                    "<xacro:unless value=\"${1 > 2}\"><a name=\"u\"/></xacro:unless>"
                    "<xacro:if value=\"${2 > 1 and not False}\"><a name=\"both\"/></xacro:if>"
                    "<xacro:if value=\"1\"><xacro:if value=\"True\"><a name=\"nested\"/></xacro:if></xacro:if>"),
              ElementsAre("t", "u", "both", "nested"));
  EXPECT_THAT(error("\n<xacro:if value=\"yes\"/>"),
              HasSubstr("line 3, <xacro:if value=\"yes\">: Xacro conditional \"yes\" evaluated to \"yes\", which is not a "
                        "boolean expression"));
}

// -- includes and substitution arguments --

TEST_F(Xacro, IncludesRelativeNamespacedGlobbedAndOptional) {
  dir.write("parts/wheel.xacro", std::string(open_robot) +
                                   "<xacro:property name=\"r\" value=\"0.1\"/>"
                                   "<xacro:macro name=\"wheel\" params=\"n\"><w name=\"${n}-${r}\"/></xacro:macro>"
                                   "<from_include name=\"included\"/></robot>");
  dir.write("parts/a_part.xacro", std::string(open_robot) + "<p name=\"a\"/></robot>");
  dir.write("parts/b_part.xacro", std::string(open_robot) + "<p name=\"b\"/></robot>");
  EXPECT_THAT(names("<xacro:include filename=\"parts/wheel.xacro\"/><xacro:wheel n=\"plain\"/>"
                    "<xacro:include filename=\"parts/wheel.xacro\" ns=\"w\"/><xacro:w.wheel n=\"ns\"/>"
                    "<x name=\"${w.r * 2}\"/>"
                    "<xacro:include filename=\"parts/*_part.xacro\"/>"
                    "<xacro:include filename=\"parts/missing.xacro\" optional=\"true\"/>"),
              ElementsAre("included", "plain-0.1", "included", "ns-0.1", "0.2", "a", "b"));
  EXPECT_THAT(error("\n<xacro:include filename=\"parts/missing.xacro\"/>"),
              HasSubstr("line 3, <xacro:include filename=\"parts/missing.xacro\">: No such file or directory"));
  dir.write("loop.xacro", std::string(open_robot) + "<xacro:include filename=\"robot.urdf.xacro\"/></robot>");
  EXPECT_THAT(error("<xacro:include filename=\"loop.xacro\"/>"), HasSubstr("includes itself"));
}

TEST_F(Xacro, ArgumentsFromTheCallerOverTheirDefaults) {
  const std::string body = "<xacro:arg name=\"side\" default=\"left\"/><xacro:arg name=\"n\" default=\"${2*2}\"/>"
                           "<a name=\"$(arg side)-$(arg n)-${xacro.arg('side')}\"/>";
  EXPECT_THAT(names(body), ElementsAre("left-4-left"));
  EXPECT_THAT(names(body, {{{"side", "right"}}, {}}), ElementsAre("right-4-right"));
  EXPECT_THAT(error("\n<a name=\"$(arg nope)\"/>"), HasSubstr("line 3, $(arg nope): undefined substitution argument 'nope'"));
}

TEST_F(Xacro, FindEnvOptenvCwdDirname) {
  dir.write("ws/deep/folder/my_pkg_dir/package.xml", "<package format=\"2\"><name>my_pkg</name></package>");
  dir.write("ws/deep/folder/my_pkg_dir/urdf/part.xacro", std::string(open_robot) + "<p name=\"found\"/></robot>");
  dir.write("ws/aaa_ignored/CATKIN_IGNORE", "");
  dir.write("ws/aaa_ignored/my_pkg/package.xml", "<package format=\"2\"><name>my_pkg</name></package>");
  setenv("HEMURO_XACRO_ENV", "from_env", 1);
  unsetenv("HEMURO_XACRO_UNSET");
  EXPECT_THAT(names("<xacro:include filename=\"$(find my_pkg)/urdf/part.xacro\"/>"
                    "<a name=\"$(env HEMURO_XACRO_ENV)\"/><b name=\"$(optenv HEMURO_XACRO_UNSET two words)\"/>"
                    "<c name=\"$(optenv HEMURO_XACRO_ENV x)\"/>",
                    {{}, {dir.path() / "ws"}}),
              ElementsAre("found", "from_env", "two words", "from_env"));
  EXPECT_EQ(value("'$(dirname)' == '" + dir.path().string() + "'"), "True");
  EXPECT_THAT(error("<a name=\"$(env HEMURO_XACRO_UNSET)\"/>"),
              HasSubstr("$(env HEMURO_XACRO_UNSET): environment variable 'HEMURO_XACRO_UNSET' is not set"));
  EXPECT_THAT(error("<a name=\"$(find no_such_pkg)\"/>", {{}, {dir.path() / "ws"}}),
              HasSubstr("resource not found: unknown package 'no_such_pkg'"));
}

// -- robot descriptions --

TEST_F(Xacro, AUrdfThatUsesXacroIsExpandedAndErrorsNameTheXacrosLines) {
  const fs::path file = dir.write("robot.urdf", std::string(open_robot) +
                                                  "<xacro:property name=\"n\" value=\"base\"/>\n"
                                                  "<link name=\"${n}\"/>\n"
                                                  "<joint name=\"j\" type=\"fixed\"><parent link=\"${n}\"/><child link=\"nowhere\"/></joint>\n"
                                                  "</robot>\n");
  try {
    load_urdf(file, {});
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint 'j' (" + file.string() + " line 4): refers to the unknown link 'nowhere'"));
  }
  EXPECT_TRUE(uses_xacro("a.urdf.xacro", ""));
  EXPECT_TRUE(uses_xacro("a.urdf", "<link name=\"${x}\"/>"));
  EXPECT_FALSE(uses_xacro("a.urdf", "<robot name=\"plain\"><link name=\"a\"/></robot>"));
}

TEST_F(Xacro, AnUnexpandedNameIsNeverALink) {
  const fs::path file = dir.write("escaped.urdf.xacro", std::string(open_robot) + "<link name=\"$${name}\"/></robot>");
  try {
    load_urdf(file, {});
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("link '${name}': the name holds xacro syntax that was not expanded"));
  }
}

// TinyXML, told its text is UTF-8, reads past the end of one cut inside a multi-byte sequence: every
// XML asset is checked first, and the error names the file, the line and the byte.
TEST_F(Xacro, TextThatIsNotUtf8IsAnErrorNamingItsLine) {
  const fs::path file = dir.write("robot.urdf.xacro", std::string(open_robot) + "<link name=\"a\"/>\n<link name=\"\xE0\xE0");
  try {
    expand_xacro(file, {});
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.element(), "XML line 3");
    EXPECT_THAT(e.message(), HasSubstr("is not UTF-8 text"));
  }
  dir.write("part.xacro", "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\"><link name=\"caf\xE9\"/></robot>");
  EXPECT_THAT(error("<xacro:include filename=\"part.xacro\"/>"), HasSubstr("part.xacro"));
  EXPECT_THAT(error("<xacro:include filename=\"part.xacro\"/>"), HasSubstr("is not UTF-8 text"));
  const fs::path plain = dir.write("plain.urdf", "<robot name=\"r\"><link name=\"\xF0\x9F\"/></robot>");
  EXPECT_THAT([&] { load_urdf(plain, {}); }, ::testing::ThrowsMessage<LoadError>(HasSubstr("byte 28 is not UTF-8 text")));
  // the fuzzer's finding: TinyXML skips the cut sequence at its end and reads past it (a SIGSEGV when the
  // text ends at a page boundary)
  const fs::path finding = test::source_dir() / "test/fuzz/corpus/xacro/xacro_invalid_utf8_reads_past_the_end.xacro";
  EXPECT_THAT([&] { expand_xacro(finding, {}); }, ::testing::ThrowsMessage<LoadError>(HasSubstr("byte 303 is not UTF-8 text")));
  // a package.xml that is not UTF-8 names no package: its folder does, as for any unreadable manifest
  dir.write("ws/pkg_folder/package.xml", "<package format=\"2\"><name>my_pkg\xE0</name></package>");
  EXPECT_THAT(expand("<a name=\"$(find pkg_folder)\"/>", {{}, {dir.path() / "ws"}}), HasSubstr("pkg_folder"));
}

// The fuzzer's findings (test/fuzz/corpus/xacro/xacro_*.xacro), expanded as fuzz_xacro expands its
// inputs, end in a LoadError.
TEST_F(Xacro, EveryFuzzerFindingIsALoadError) {
  XacroOptions options;
  options.args = {{"prefix", "r1_"}, {"arm", "true"}};
  options.package_paths = {test::fixtures_dir() / "xacro" / "ws"};
  std::size_t findings = 0;
  for (const auto& entry : fs::directory_iterator(test::source_dir() / "test/fuzz/corpus/xacro")) {
    if (entry.path().filename().string().rfind("xacro_", 0) != 0) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const fs::path file = dir.write("fuzz_input.urdf.xacro", std::string{std::istreambuf_iterator<char>(in), {}});
    EXPECT_THROW(expand_xacro(file, options), LoadError) << entry.path().filename();
    ++findings;
  }
  EXPECT_EQ(findings, 1u);
}

} // namespace
} // namespace hemuro::physics
