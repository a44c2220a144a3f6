# storage: durable state on disk (journals). Standard C++ and POSIX only.
hemuro_layer(hemuro_storage SOURCES journal.cpp)
