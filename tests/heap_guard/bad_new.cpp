// Fixture for the heap guard's own test: core-style code that allocates.
// The guard must reject the library built from this file.
int* makeOne() { return new int(1); }
