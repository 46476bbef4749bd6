#pragma once
// Counts the heap allocations of the calling thread in a scope (other threads, such as Fast DDS's,
// are not counted): link allocation_counter.cc (it replaces the global operator new of the test
// executable, so give such a test its own executable).

namespace hgv::test {

class CountAllocations {
 public:
  CountAllocations();  // starts counting from zero
  ~CountAllocations();
  long count() const;
};

}  // namespace hgv::test
