# Instrumented builds, each in its own build folder (./kit test --sanitize, ./kit fuzz):
#   -DDEMKIT_SANITIZE=ON  AddressSanitizer + UndefinedBehaviorSanitizer, stop at the first report
#   -DDEMKIT_FUZZ=ON      the libFuzzer targets of fuzz/ (clang), with ASan + UBSan
option(DEMKIT_SANITIZE "Build with ASan + UBSan (-fno-sanitize-recover)" OFF)
option(DEMKIT_FUZZ "Build the libFuzzer targets of fuzz/ (clang only)" OFF)
if(DEMKIT_SANITIZE OR DEMKIT_FUZZ)
  set(_demkit_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${_demkit_san})
  add_link_options(${_demkit_san})
endif()
if(DEMKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DEMKIT_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
