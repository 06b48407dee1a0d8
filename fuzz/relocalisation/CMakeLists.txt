# The relocalisation vocabulary file (config/vocabulary/, core/relocalisation/vocabulary.h).
find_package(ZLIB REQUIRED)
wsdf_add_fuzzer(NAME vocabulary_fuzzer SOURCES vocabulary_fuzzer.cc LIBS wsdf_relocalisation ZLIB::ZLIB)
