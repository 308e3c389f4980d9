#pragma once
// The entry point every fuzz target defines (libFuzzer's). The same source builds a libFuzzer
// executable (AGTRACK_FUZZ) and, in every build, a replay driver (replay_main.cpp) that feeds the
// seed corpus and the regression inputs through it under ctest.
//
// A target returns normally for input it rejects with the documented error type; any other
// exception, a crash, a sanitizer report or an allocation beyond libFuzzer's limit is a finding.

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
