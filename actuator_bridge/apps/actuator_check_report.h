#pragma once
// How `check-actuator` reports: a pass/fail table for people, a JUnit XML file for CI.

#include <ostream>
#include <string>
#include <vector>

#include "actuator_check.h"

namespace hgv::can {

void PrintCheckTable(std::ostream& out, const std::vector<CheckResult>& results);
// <testsuite name="check-actuator"> with one <testcase> per check (classname: `target`).
std::string JunitXml(const std::vector<CheckResult>& results, const std::string& target);
bool AllPassed(const std::vector<CheckResult>& results);  // skipped ones do not fail

}  // namespace hgv::can
