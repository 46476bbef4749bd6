// The translation unit that carries the test suite's precompiled header (tests/CMakeLists.txt).
