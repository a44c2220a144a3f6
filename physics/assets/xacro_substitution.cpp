#include "physics/assets/xacro_substitution.hpp"

#include "physics/assets/xacro_expression.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <system_error>

namespace hemuro::physics::xacro {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& message) { throw ExpressionError(message); }

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string joined(const std::vector<std::string>& items, std::size_t from) {
  std::string out;
  for (std::size_t i = from; i < items.size(); ++i) out += (i > from ? " " : "") + items[i];
  return out;
}

// fnmatch: *, ?, [abc], [!abc], [a-z].
bool matches(std::string_view pattern, std::string_view name) {
  std::size_t p = 0, n = 0, star = std::string_view::npos, resume = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = n;
      continue;
    }
    bool ok = false;
    std::size_t next = p + 1;
    if (p < pattern.size() && pattern[p] == '?') {
      ok = true;
    } else if (p < pattern.size() && pattern[p] == '[' && pattern.find(']', p + 2) != std::string_view::npos) {
      const std::size_t close = pattern.find(']', p + 2);
      std::size_t i = p + 1;
      const bool negate = pattern[i] == '!';
      if (negate) ++i;
      bool in = false;
      for (; i < close; ++i) {
        if (i + 2 < close && pattern[i + 1] == '-') {
          in = in || (name[n] >= pattern[i] && name[n] <= pattern[i + 2]);
          i += 2;
        } else {
          in = in || name[n] == pattern[i];
        }
      }
      ok = in != negate;
      next = close + 1;
    } else if (p < pattern.size()) {
      ok = pattern[p] == name[n];
    }
    if (ok) {
      p = next;
      ++n;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      n = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

} // namespace

std::string substitute(const std::string& content, const Substitution& context) {
  if (content == "cwd") {
    std::error_code ec;
    return fs::current_path(ec).string();
  }
  const auto w = words(content);
  if (w.empty()) fail("$() names no substitution command");
  const std::string& command = w[0];
  const auto exactly = [&](std::size_t n, const char* what) {
    if (w.size() != n + 1) fail("$(" + command + ") takes " + what + " (got '$(" + content + ")')");
  };
  if (command == "arg") {
    exactly(1, "the argument's name");
    auto it = context.args.find(w[1]);
    if (it == context.args.end())
      fail("undefined substitution argument '" + w[1] + "' (declare it with <xacro:arg name=\"" + w[1] +
           "\" default=\"...\"/>, or give it: urdf_args in the model file, --arg in check-model)");
    return it->second;
  }
  if (command == "find") {
    exactly(1, "a package name");
    const auto found = context.packages.find_package(w[1]);
    if (!found.ok()) fail("resource not found: " + found.error);
    return fs::absolute(found.path).lexically_normal().string();  // rospack gives absolute paths
  }
  if (command == "env") {
    exactly(1, "a variable's name");
    const char* value = std::getenv(w[1].c_str());
    if (!value) fail("environment variable '" + w[1] + "' is not set");
    return value;
  }
  if (command == "optenv") {
    if (w.size() < 2) fail("$(optenv) takes a variable's name and an optional default");
    const char* value = std::getenv(w[1].c_str());
    return value ? std::string{value} : joined(w, 2);
  }
  if (command == "dirname") {
    exactly(0, "nothing");
    return fs::absolute(context.current_file).parent_path().lexically_normal().string();
  }
  if (command == "eval") fail("$(eval ...) is not supported by hemuro's xacro (write the expression as ${...})");
  if (command == "anon") fail("$(anon ...) is not supported by hemuro's xacro (its names differ from run to run)");
  fail("unknown substitution command '$(" + command + ")' (known: arg, find, env, optenv, cwd, dirname)");
}

bool is_glob(const std::string& spec) { return spec.find_first_of("*?[") != std::string::npos; }

std::vector<fs::path> include_files(const std::string& spec, const fs::path& current_file) {
  fs::path path = spec;
  if (path.is_relative()) path = current_file.parent_path() / path;
  if (!is_glob(spec)) return {path};
  const fs::path folder = path.parent_path();
  if (is_glob(folder.string())) fail("a glob in a folder's name ('" + spec + "') is not supported; glob file names only");
  const std::string pattern = path.filename().string();
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(folder.empty() ? fs::path(".") : folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name[0] == '.' && pattern[0] != '.') continue;
    if (matches(pattern, name)) out.push_back(folder / name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace hemuro::physics::xacro
