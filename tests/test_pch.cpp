// Compiles the test programs' precompiled header (tests/CMakeLists.txt); no code of its own.
