// A shared library that is no hemuro module: it exports neither hemuro_module_abi nor hemuro_module_table.
extern "C" int hemuro_test_not_a_module() { return 42; }
