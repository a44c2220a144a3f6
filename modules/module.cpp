#include "modules/module.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <system_error>

namespace hemuro::modules {

namespace fs = std::filesystem;

namespace {

fs::path executable_folder() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path{} : exe.parent_path();
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

using Text = const char* (*)();
using Table = const void* (*)();

// The module's table from `file`, which exists; throws ModuleError naming the file when it is no
// module of this build.
const void* load(const fs::path& file, const std::string& what) {
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw ModuleError(what + ", and " + file.string() + " cannot be loaded: " + (why ? why : "no reason given") +
                      " (a library it needs is missing? scripts/bootstrap installs them)");
  }
  const auto module_abi = reinterpret_cast<Text>(dlsym(handle, "hemuro_module_abi"));
  const auto module_table = reinterpret_cast<Table>(dlsym(handle, "hemuro_module_table"));
  if (module_abi == nullptr || module_table == nullptr)
    throw ModuleError(what + ", and " + file.string() + " is none (no hemuro_module_abi, hemuro_module_table)");
  if (std::strcmp(module_abi(), abi()) != 0)
    throw ModuleError(what + ", and " + file.string() + " belongs to another build (" + module_abi() + ", this is " +
                      abi() + "): build or install hemuro and its modules together");
  return module_table();
}

} // namespace

const char* abi() { return HEMURO_MODULE_ABI; }

std::vector<fs::path> search_path() {
  std::vector<fs::path> out;
  if (const char* path = std::getenv("HEMURO_MODULE_PATH")) {
    std::string item;
    for (const char* c = path;; ++c) {
      if (*c == ':' || *c == '\0') {
        if (!item.empty()) out.emplace_back(item);
        item.clear();
        if (*c == '\0') break;
      } else {
        item += *c;
      }
    }
    return out;
  }
  const fs::path exe = executable_folder();
  if (!exe.empty()) {
    out.push_back((exe / HEMURO_INSTALLED_MODULE_DIR).lexically_normal());
    out.push_back(exe / "modules");
  }
  return out;
}

const void* open_table(const std::string& name, const std::string& needed_for) {
  static std::mutex mutex;
  static std::map<std::string, const void*> opened;
  std::lock_guard lock{mutex};
  if (const auto it = opened.find(name); it != opened.end()) return it->second;
  const std::string file = "libhemuro_" + name + ".so";
  const std::string what = needed_for + " needs hemuro's " + name + " module";
  std::vector<std::string> tried;
  for (const auto& folder : search_path()) {
    const fs::path candidate = folder / file;
    std::error_code error;
    if (!fs::is_regular_file(candidate, error)) {
      tried.push_back(candidate.string());
      continue;
    }
    const void* table = load(candidate, what);
    opened.emplace(name, table);
    return table;
  }
  throw ModuleError(what + ", which is missing: " +
                    (tried.empty() ? std::string{"HEMURO_MODULE_PATH names no folder"} : "no " + joined(tried)) +
                    " (build it: cmake --build build; install hemuro again; or point HEMURO_MODULE_PATH to its folder)");
}

} // namespace hemuro::modules
