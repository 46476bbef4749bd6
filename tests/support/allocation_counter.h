#pragma once
// Counts heap allocations in a scope: link allocation_counter.cc (it replaces the global operator
// new of the test executable, so give such a test its own executable).

namespace hgv::test {

class CountAllocations {
 public:
  CountAllocations();  // starts counting from zero
  ~CountAllocations();
  long count() const;
};

}  // namespace hgv::test
