#pragma once
// Parts of hemuro built as shared modules, opened when a command needs them, so that a process
// loads only the libraries its work uses (docs/design.md, "Modules"):
//
//   module          file                        brings                         for
//   world_sources   libhemuro_world_sources.so  libsdformat, assimp            a world read from its source files, a mesh other than binary STL
//   milp            libhemuro_milp.so           GLPK                           the exact baseline of `hemuro compare`
//   nodes           libhemuro_nodes.so          CAF's networking and OpenSSL   `hemuro node`, the nodes of `run --nodes` and `chaos --nodes`
//   ros1            libhemuro_ros1.so           roscpp, actionlib              the ros backend
//
// A module exports two C functions: hemuro_module_abi(), the build it belongs to, and
// hemuro_module_table(), a table of C++ function pointers (its header names it: e.g.
// optimize/milp_module.hpp). Only the `hemuro` command opens modules: it links a front in place of
// each module's code (the same functions, forwarding to the table), while the tests and benchmarks
// link that code itself. A module is opened once per process and never closed.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace hemuro::modules {

// A module that is not found, cannot be loaded, or belongs to another build of hemuro. The message
// names the module, what needs it, and the files tried.
class ModuleError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The folders searched, in order: those of HEMURO_MODULE_PATH (separated by ':') when it is set;
// otherwise beside the executable, <exe>/../lib/hemuro (an installed hemuro) and <exe>/modules (the
// build tree).
std::vector<std::filesystem::path> search_path();

// The table of module `name` (libhemuro_<name>.so), opened on first use; thread-safe. `needed_for`
// says what needs it, for the error. Throws ModuleError.
const void* open_table(const std::string& name, const std::string& needed_for);

template <class Table>
const Table& table(const std::string& name, const std::string& needed_for) {
  return *static_cast<const Table*>(open_table(name, needed_for));
}

// The build a module must belong to (HEMURO_MODULE_ABI: the version and an identifier of the build folder).
const char* abi();

} // namespace hemuro::modules
