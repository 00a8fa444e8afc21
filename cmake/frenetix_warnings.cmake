# Warnings are errors in our own targets only; third-party headers come in as SYSTEM includes
# through their imported targets, so their warnings never fail our build.
# Not used: -Wnull-dereference, which GCC 12 at -O3 reports inside libstdc++'s own vector code.
function(frenetix_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
  if(FRENETIX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # GCC 12 reports std::string concatenation at -O3 as overlapping memcpy (GCC bug 105651, a
  # false positive fixed in GCC 13); it fires inside libstdc++ for code such as "a" + s + "b".
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(FRENETIX_FUZZ)
    # Coverage for libFuzzer in every frenetix target; the fuzzer executables add its main.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                             -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(FRENETIX_TSAN)
    # TBB's headers stay uninstrumented like its library (tools/tsan/ignorelist.txt); what TBB
    # synchronises is told to ThreadSanitizer by frenetix::TsanRegion.
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer
      -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/tools/tsan/ignorelist.txt)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
  if(FRENETIX_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
