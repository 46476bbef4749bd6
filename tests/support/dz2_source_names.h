#pragma once
// Test names for the parameterised tests that run once per dz2/dt source (Remark 13).

#include <gtest/gtest.h>

#include "hgv/controller/gains.h"

namespace hgv::test {

inline const auto kAllDz2Sources =
    ::testing::Values(control::Dz2Source::kFixedTimeDifferentiator,
                      control::Dz2Source::kFilteredDerivative, control::Dz2Source::kObserverDirect);

inline std::string Dz2SourceTestName(const ::testing::TestParamInfo<control::Dz2Source>& info) {
  switch (info.param) {
    case control::Dz2Source::kFixedTimeDifferentiator:
      return "Differentiator";
    case control::Dz2Source::kFilteredDerivative:
      return "Filtered";
    case control::Dz2Source::kObserverDirect:
      return "Direct";
  }
  return "Unknown";
}

}  // namespace hgv::test
