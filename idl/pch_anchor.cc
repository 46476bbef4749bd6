// The translation unit that carries the DDS targets' precompiled header (idl/CMakeLists.txt).
