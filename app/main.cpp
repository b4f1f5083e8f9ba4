// Placeholder while the foundation work lands the CLI.
#include <cstdio>
int main() {
  std::puts("riprap " RIPRAP_VERSION);
  return 0;
}
