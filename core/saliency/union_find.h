// Union-find over indices 0..n-1 (path halving; the smaller root wins a union,
// so roots, and the labels derived from them, do not depend on merge order).
#pragma once

#include <numeric>
#include <vector>

namespace salsa::saliency {

inline std::vector<int> MakeDisjointSets(int n) {
  std::vector<int> parent(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  return parent;
}

inline int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

inline void Union(std::vector<int>& parent, int a, int b) {
  a = Find(parent, a);
  b = Find(parent, b);
  if (a < b)
    parent[b] = a;
  else if (b < a)
    parent[a] = b;
}

}  // namespace salsa::saliency
