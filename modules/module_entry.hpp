#pragma once
// The two C functions every module exports (modules/module.hpp), in the module's one entry file:
//   HEMURO_MODULE_ENTRY(table)   where `table` is an object of the module's table type
// HEMURO_MODULE_ABI comes from the module's build (cmake/HemuroModules.cmake).

#ifndef HEMURO_MODULE_ABI
#error "HEMURO_MODULE_ABI: a module's entry is compiled by hemuro_module() (cmake/HemuroModules.cmake)"
#endif

#define HEMURO_MODULE_ENTRY(table)                                                                      \
  extern "C" __attribute__((visibility("default"))) const char* hemuro_module_abi() { return HEMURO_MODULE_ABI; } \
  extern "C" __attribute__((visibility("default"))) const void* hemuro_module_table() { return &(table); }
