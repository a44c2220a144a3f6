// The dashboard module's entry (web/dashboard_module.hpp).
#include "web/dashboard_module.hpp"

#include "modules/module_entry.hpp"

namespace {
const hemuro::web::DashboardModule table{&hemuro::web::make_dashboard_server};
}

HEMURO_MODULE_ENTRY(table)
