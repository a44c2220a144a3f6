# storage: durable state on disk (journals, output files). Standard C++ and POSIX only.
hemuro_layer(hemuro_storage SOURCES journal.cpp output_file.cpp)
