# The shared scenario corpus' manifest and folder lookup, for the tests and benchmarks only (not
# installed, not part of frenetix::frenetix).
add_library(frenetix_corpus STATIC manifest.cpp)
add_library(frenetix::corpus ALIAS frenetix_corpus)
target_include_directories(frenetix_corpus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frenetix_corpus PUBLIC frenetix::common)
frenetix_target_defaults(frenetix_corpus)
