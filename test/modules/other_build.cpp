// A module of another build of hemuro (its HEMURO_MODULE_ABI differs from this build's).
#include "modules/module_entry.hpp"

namespace {
const int table = 7;
}

HEMURO_MODULE_ENTRY(table)
