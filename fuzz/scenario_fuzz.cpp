// libFuzzer target for the scenario model (core/scenario.hpp).
//
// Every input is YAML text. parse_scenario_yaml may reject it, but only by throwing
// ScenarioError: any other exception escaping it is a finding. A scenario that parses must
//   - validate() without throwing, and check() must agree with validate() (throws ScenarioError
//     exactly when validate() lists problems, with the same problems);
//   - survive the round trip: to_yaml() parses again, its to_yaml() is the same text and it
//     validates to the same problems.
// Any violation prints what happened and aborts, so libFuzzer saves the input as a crash.
// Crashes and UB inside the project (ASan, UBSan) are findings as well.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/scenario.hpp"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "\n=== scenario_fuzz finding: %s\n%s\n", what, detail.c_str());
  std::fflush(stderr);
  std::abort();
}

std::string lines(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += "  " + s + "\n";
  return out;
}

// Calls f(); ScenarioError is passed to on_error (nullptr: a finding), any other exception is
// a finding. Returns whether f() returned normally.
template <class F>
bool guarded(const char* stage, F&& f, bool scenario_error_allowed) {
  try {
    f();
    return true;
  } catch (const swarm::ScenarioError& e) {
    if (!scenario_error_allowed)
      finding(stage, std::string("unexpected ScenarioError: ") + e.what());
    return false;
  } catch (const std::exception& e) {
    finding(stage,
            std::string("exception of undocumented type ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    finding(stage, "exception not derived from std::exception");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);

  swarm::Scenario s;
  if (!guarded(
          "parse_scenario_yaml(input)", [&] { s = swarm::parse_scenario_yaml(text, "fuzz"); },
          true))
    return 0;  // rejected with the documented error: fine

  std::vector<std::string> problems;
  guarded(
      "validate(parsed)", [&] { problems = swarm::validate(s); }, false);
  bool threw = false;
  try {
    swarm::check(s);
  } catch (const swarm::ScenarioError& e) {
    threw = true;
    if (e.problems() != problems)
      finding("check(parsed)", "check() problems differ from validate():\n" + lines(e.problems()) +
                                   "validate():\n" + lines(problems));
  } catch (const std::exception& e) {
    finding("check(parsed)",
            std::string("exception of undocumented type ") + typeid(e).name() + ": " + e.what());
  }
  if (threw != !problems.empty())
    finding("check(parsed)", "check() threw " + std::string(threw ? "" : "nothing ") +
                                 "but validate() listed:\n" + lines(problems));

  std::string yaml1;
  guarded(
      "to_yaml(parsed)", [&] { yaml1 = swarm::to_yaml(s); }, false);

  swarm::Scenario s2;
  try {
    s2 = swarm::parse_scenario_yaml(yaml1, "round-trip");
  } catch (const std::exception& e) {
    finding("parse_scenario_yaml(to_yaml(parsed))",
            std::string("the written scenario does not parse again: ") + e.what() +
                "\n--- to_yaml:\n" + yaml1);
  }
  std::string yaml2;
  guarded(
      "to_yaml(reparsed)", [&] { yaml2 = swarm::to_yaml(s2); }, false);
  if (yaml1 != yaml2)
    finding("round trip",
            "to_yaml differs after a re-parse\n--- first:\n" + yaml1 + "--- second:\n" + yaml2);

  std::vector<std::string> problems2;
  guarded(
      "validate(reparsed)", [&] { problems2 = swarm::validate(s2); }, false);
  if (problems2 != problems)
    finding("round trip", "validate() differs after a re-parse:\n" + lines(problems) +
                              "--- after:\n" + lines(problems2));
  return 0;
}
