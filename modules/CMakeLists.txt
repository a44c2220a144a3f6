# modules: opening the parts of hemuro built as shared modules (modules/module.hpp), on demand.
# The lowest layer: the standard library, POSIX and the dynamic loader only.
hemuro_layer(hemuro_modules STATIC SOURCES module.cpp DEPENDS ${CMAKE_DL_LIBS})
target_compile_definitions(hemuro_modules PRIVATE HEMURO_MODULE_ABI="${HEMURO_MODULE_ABI}"
                                                  HEMURO_INSTALLED_MODULE_DIR="${HEMURO_INSTALLED_MODULE_DIR}")
