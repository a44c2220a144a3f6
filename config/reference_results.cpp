#include "config/reference_results.hpp"

#include "config/yaml_entry.hpp"

namespace hemuro::config {

namespace {

const Parameter* find(const std::vector<Parameter>& parameters, const std::string& name) {
  for (const auto& p : parameters)
    if (p.decl.name == name) return &p;
  return nullptr;
}

} // namespace

std::vector<ReferenceResult> read_references(const Entry& section, const std::vector<Parameter>& parameters) {
  std::vector<ReferenceResult> out;
  for (const Entry& item : section.items()) {
    item.only_keys({"when", "makespan_s", "source"});
    ReferenceResult r;
    if (auto when = item.find("when"))
      for (const auto& [name, value] : when->members()) {
        const Parameter* p = find(parameters, name);
        if (!p) value.fail("'" + name + "' is not a parameter of this scenario");
        const CheckedValue c = check_parameter_value(p->decl, value.as_string());
        if (!c.error.empty()) value.fail(c.error);
        r.when[name] = c.value;
      }
    r.makespan_s = item.at("makespan_s").positive();
    r.source = item.at("source").as_string();
    out.push_back(std::move(r));
  }
  return out;
}

const ReferenceResult* matching_reference(const std::vector<ReferenceResult>& references,
                                          const std::vector<Parameter>& parameters) {
  for (const auto& r : references) {
    bool all = true;
    for (const auto& [name, value] : r.when) {
      const Parameter* p = find(parameters, name);
      all = all && p && p->value == value;
    }
    if (all) return &r;
  }
  return nullptr;
}

} // namespace hemuro::config
