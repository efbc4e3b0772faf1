// The program that precompiles the tests' headers (cmake/RidescopeTests.cmake). It holds
// no test; gtest's main runs nothing.
