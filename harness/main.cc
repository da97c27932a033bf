// The `salsa` command line. Placeholder until the harness lands.
#include <cstdio>

int main() {
  std::puts("salsa " SALSA_VERSION);
  return 0;
}
