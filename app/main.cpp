#include <cstdio>
int main() { std::puts("walklab " WALKLAB_VERSION); }
