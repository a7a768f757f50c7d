// YAML onto the Protobuf scenario schema by reflection, then defaults, overrides and validation.
#include "core/scenario.hpp"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/reflection.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/faults.hpp"

namespace swarm {
namespace {

namespace pb = google::protobuf;
using scenario::Algorithm;
using scenario::Distribution;

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

// Walks a YAML tree onto a message, collecting every problem instead of stopping at the first.
class YamlToProto {
 public:
  explicit YamlToProto(std::string origin) : origin_(std::move(origin)) {}

  void message(const YAML::Node& node, pb::Message* msg, const std::string& path) {
    if (!node.IsMap()) {
      fail(node, path.empty() ? "the scenario must be a mapping of fields" : path,
           "expected a mapping of fields");
      return;
    }
    std::set<std::string> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) {  // found by fuzz/scenario_fuzz: `{[a]: 1}`
        fail(kv.first, path.empty() ? "(top level)" : path, "a field name must be plain text");
        continue;
      }
      const std::string name = kv.first.Scalar();
      const std::string field_path = path.empty() ? name : path + "." + name;
      if (!seen.insert(name).second) {  // YAML would keep the last silently
        fail(kv.first, field_path, "given twice");
        continue;
      }
      field(kv.first, kv.second, msg, field_path);
    }
  }

  std::vector<std::string> problems;

 private:
  // One `name: value` of a mapping onto its field of `msg`.
  void field(const YAML::Node& key, const YAML::Node& value, pb::Message* msg,
             const std::string& path) {
    const pb::Descriptor* desc = msg->GetDescriptor();
    const pb::FieldDescriptor* f = desc->FindFieldByName(key.Scalar());
    if (f == nullptr) {
      std::vector<std::string> known;
      for (int i = 0; i < desc->field_count(); ++i) known.push_back(desc->field(i)->name());
      fail(key, path, "unknown field (known here: " + join(known, ", ") + ")");
    } else if (value.IsNull()) {
      fail(value, path, "has no value");
    } else if (f->is_repeated()) {
      list(value, msg, f, path);
    } else if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      message(value, msg->GetReflection()->MutableMessage(msg, f), path);
    } else {
      scalar(value, msg, f, path);
    }
  }

  void list(const YAML::Node& value, pb::Message* msg, const pb::FieldDescriptor* f,
            const std::string& path) {
    if (!value.IsSequence()) {
      fail(value, path, "expected a list");
      return;
    }
    const pb::Reflection* refl = msg->GetReflection();
    refl->ClearField(msg, f);  // a list in the file replaces the default list
    int i = 0;
    for (const auto& item : value) {
      const std::string item_path = path + "[" + std::to_string(i++) + "]";
      if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
        message(item, refl->AddMessage(msg, f), item_path);
      } else {
        fail(item, item_path, "lists of scalars are not part of the schema");
      }
    }
  }

  void fail(const YAML::Node& node, const std::string& path, const std::string& what) {
    std::string where = origin_;
    if (node.Mark().line >= 0) where += ":" + std::to_string(node.Mark().line + 1);
    problems.push_back(where + ": " + path + ": " + what);
  }

  void scalar(const YAML::Node& v, pb::Message* msg, const pb::FieldDescriptor* f,
              const std::string& path) {
    if (!v.IsScalar()) {
      fail(v, path,
           "expected a single value, got a " + std::string(v.IsMap() ? "mapping" : "list"));
      return;
    }
    switch (f->cpp_type()) {
      case pb::FieldDescriptor::CPPTYPE_DOUBLE:
      case pb::FieldDescriptor::CPPTYPE_FLOAT:
        return set_number(v, msg, f, path);
      case pb::FieldDescriptor::CPPTYPE_UINT32:
      case pb::FieldDescriptor::CPPTYPE_UINT64:
        return set_unsigned(v, msg, f, path);
      case pb::FieldDescriptor::CPPTYPE_INT32:
      case pb::FieldDescriptor::CPPTYPE_INT64:
        return set_integer(v, msg, f, path);
      case pb::FieldDescriptor::CPPTYPE_BOOL:
        return set_bool(v, msg, f, path);
      case pb::FieldDescriptor::CPPTYPE_STRING:
        msg->GetReflection()->SetString(msg, f, v.Scalar());
        return;
      case pb::FieldDescriptor::CPPTYPE_ENUM:
        return set_enum(v, msg, f, path);
      case pb::FieldDescriptor::CPPTYPE_MESSAGE:
        break;
    }
    fail(v, path, "unsupported field type");
  }

  void set_number(const YAML::Node& v, pb::Message* msg, const pb::FieldDescriptor* f,
                  const std::string& path) {
    const std::string text = v.Scalar();
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(text.c_str(), &end);
    // Subnormals are refused whichever way they are written (0x1p-1074 parses without ERANGE,
    // but its decimal form 5e-324 does not): what to_yaml writes must parse again.
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d) ||
        std::fpclassify(d) == FP_SUBNORMAL) {
      fail(v, path, "expected a finite number, got '" + text + "'");
      return;
    }
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_DOUBLE) {
      msg->GetReflection()->SetDouble(msg, f, d);
    } else {
      msg->GetReflection()->SetFloat(msg, f, static_cast<float>(d));
    }
  }

  void set_unsigned(const YAML::Node& v, pb::Message* msg, const pb::FieldDescriptor* f,
                    const std::string& path) {
    const std::string text = v.Scalar();
    if (text.empty() || text[0] == '-') {
      fail(v, path, "expected a non-negative integer, got '" + text + "'");
      return;
    }
    char* end = nullptr;
    errno = 0;
    const unsigned long long u = std::strtoull(text.c_str(), &end, 10);
    const bool is32 = f->cpp_type() == pb::FieldDescriptor::CPPTYPE_UINT32;
    if (*end != '\0' || errno == ERANGE || (is32 && u > 0xFFFFFFFFull)) {
      fail(v, path, "expected a non-negative integer, got '" + text + "'");
      return;
    }
    if (is32) {
      msg->GetReflection()->SetUInt32(msg, f, static_cast<std::uint32_t>(u));
    } else {
      msg->GetReflection()->SetUInt64(msg, f, u);
    }
  }

  void set_integer(const YAML::Node& v, pb::Message* msg, const pb::FieldDescriptor* f,
                   const std::string& path) {
    const std::string text = v.Scalar();
    char* end = nullptr;
    errno = 0;
    const long long i = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE) {
      fail(v, path, "expected an integer, got '" + text + "'");
      return;
    }
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_INT32) {
      msg->GetReflection()->SetInt32(msg, f, static_cast<std::int32_t>(i));
    } else {
      msg->GetReflection()->SetInt64(msg, f, i);
    }
  }

  void set_bool(const YAML::Node& v, pb::Message* msg, const pb::FieldDescriptor* f,
                const std::string& path) {
    const std::string t = lower(v.Scalar());
    if (t == "true" || t == "yes" || t == "on") {
      msg->GetReflection()->SetBool(msg, f, true);
    } else if (t == "false" || t == "no" || t == "off") {
      msg->GetReflection()->SetBool(msg, f, false);
    } else {
      fail(v, path, "expected true or false, got '" + v.Scalar() + "'");
    }
  }

  void set_enum(const YAML::Node& v, pb::Message* msg, const pb::FieldDescriptor* f,
                const std::string& path) {
    const pb::EnumDescriptor* e = f->enum_type();
    std::vector<std::string> names;
    for (int i = 1; i < e->value_count(); ++i) {  // value 0 is "unspecified"
      const std::string n = lower(e->value(i)->name());
      if (n == lower(v.Scalar())) {
        msg->GetReflection()->SetEnum(msg, f, e->value(i));
        return;
      }
      names.push_back(n);
    }
    fail(v, path, "unknown value '" + v.Scalar() + "' (one of: " + join(names, ", ") + ")");
  }

  std::string origin_;
};

// Area a resource needs so that random placement (discs that do not overlap) still succeeds
// quickly: random sequential packing jams near 55% cover; allow at most 25%.
double area_per_resource(double radius) {
  return kPi * radius * radius / 0.25;
}

// The shortest text that reads back as the same double.
std::string shortest(double d) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

void emit(YAML::Emitter& out, const pb::Message& msg) {
  const pb::Descriptor* desc = msg.GetDescriptor();
  const pb::Reflection* refl = msg.GetReflection();
  out << YAML::BeginMap;
  for (int i = 0; i < desc->field_count(); ++i) {
    const pb::FieldDescriptor* f = desc->field(i);
    if (f->is_repeated()) {
      const int n = refl->FieldSize(msg, f);
      if (n == 0) continue;
      out << YAML::Key << f->name() << YAML::Value << YAML::BeginSeq;
      for (int j = 0; j < n; ++j) emit(out, refl->GetRepeatedMessage(msg, f, j));
      out << YAML::EndSeq;
      continue;
    }
    if (f->has_presence() && !refl->HasField(msg, f)) continue;
    out << YAML::Key << f->name() << YAML::Value;
    switch (f->cpp_type()) {
      case pb::FieldDescriptor::CPPTYPE_DOUBLE:
        out << shortest(refl->GetDouble(msg, f));
        break;
      case pb::FieldDescriptor::CPPTYPE_FLOAT:
        out << refl->GetFloat(msg, f);
        break;
      case pb::FieldDescriptor::CPPTYPE_UINT32:
        out << refl->GetUInt32(msg, f);
        break;
      case pb::FieldDescriptor::CPPTYPE_UINT64:
        out << refl->GetUInt64(msg, f);
        break;
      case pb::FieldDescriptor::CPPTYPE_INT32:
        out << refl->GetInt32(msg, f);
        break;
      case pb::FieldDescriptor::CPPTYPE_INT64:
        out << refl->GetInt64(msg, f);
        break;
      case pb::FieldDescriptor::CPPTYPE_BOOL:
        out << refl->GetBool(msg, f);
        break;
      case pb::FieldDescriptor::CPPTYPE_STRING:
        out << refl->GetString(msg, f);
        break;
      case pb::FieldDescriptor::CPPTYPE_ENUM:
        out << lower(refl->GetEnum(msg, f)->name());
        break;
      case pb::FieldDescriptor::CPPTYPE_MESSAGE:
        emit(out, refl->GetMessage(msg, f));
        break;
    }
  }
  out << YAML::EndMap;
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> problems)
    : std::runtime_error("invalid scenario:\n  " + join(problems, "\n  ")),
      problems_(std::move(problems)) {}

Scenario default_scenario() {
  Scenario s;
  s.set_name("unnamed");
  s.set_algorithm(scenario::CPFA);
  s.set_seed(1);
  s.set_replicates(1);
  auto* a = s.mutable_arena();
  a->set_width_m(10);
  a->set_height_m(10);
  a->set_forage_inset_m(0.085);
  auto* r = s.mutable_robots();
  r->set_count(24);
  r->set_radius_m(0.085);
  r->set_forward_speed_mps(0.16);
  r->set_rotation_speed_radps(1.33);  // the research code's timed turns: 8 cm/s over 0.105 m
  r->set_search_step_m(0.08);
  r->set_resource_sensing_radius_m(2.0 * std::sqrt(2.0) * 0.05);  // ch. 5.6.1
  r->set_pickup_radius_m(0.13);
  r->set_collision_sensing_radius_m(0.25);
  r->set_avoidance_step_m(0.08);
  r->set_density_radius_m(4.0 * std::sqrt(2.0) * 0.05);
  r->set_density_count(scenario::AROUND_ROBOT);
  r->set_informed_turn(scenario::RESEARCH_CODE);
  r->set_target_tolerance_m(0.05);
  r->set_angle_tolerance_rad(0.1);
  r->set_survey(true);
  r->set_depot_reply_timeout_s(1.0);
  r->set_collision_rule(scenario::PROXIMITY);  // the ch. 5-6 research code's
  r->set_avoidance_cone_deg(37.5);
  r->set_avoidance_delay_min_s(0);
  r->set_avoidance_delay_max_s(1);
  r->set_search_steps(scenario::TIMED);
  r->set_informed_trip_patience(3);  // ours: the research code never gives up
  r->set_search_step_patience(0);    // the research code; ch. 4 scenarios: 3 (ours)
  auto* d = s.mutable_depots();
  d->set_count(4);
  d->set_radius_m(0.25);
  d->set_marker_radius_m(0);
  d->set_clear_radius_m(0);
  d->set_cpfa_nest(scenario::TOTAL_AREA);
  d->set_placement(scenario::UNIFORM);
  d->set_speed_mps(0.032);
  d->set_capacity(24);
  d->set_central_radius_m(0.25);
  d->set_transport_speed_mps(0.16);
  auto* res = s.mutable_resources();
  res->set_distribution(scenario::PARTIALLY_CLUSTERED);
  res->set_count(256);
  res->set_radius_m(0.05);
  res->set_grid_spacing_m(0.15);
  res->set_replenish(false);
  res->set_corner_inset_m(1.75);
  res->set_edge_inset_m(2.0);
  s.mutable_stop()->set_duration_s(720);
  s.mutable_stop()->set_collected_fraction(0);
  s.mutable_metrics()->set_fraction(0.88);
  s.mutable_metrics()->set_collected(scenario::DELIVERED);
  s.mutable_noise()->set_odometry_error(0);
  s.mutable_radio()->set_communication_radius_m(2.0);
  s.mutable_radio()->set_depot_status_period_s(1.0);
  s.mutable_radio()->set_depot_news(true);
  s.mutable_security()->set_data_protection(scenario::ENCRYPT);
  s.mutable_radio()->set_liveliness_lease_s(1.0);
  auto* t = s.mutable_timing();
  t->set_tick_rate_hz(32);
  t->set_probability_check_period_s(5.0);
  t->set_controller_clock_start(1);
  t->set_informed_decay_clock(scenario::SECONDS);
  s.mutable_ddsa()->set_gap_m(0.41);
  auto* tr = s.mutable_transport();
  tr->set_regions(1);
  tr->set_scale_capacity(false);
  tr->set_base_capacity(4);
  tr->set_delivery_depots(0);
  tr->set_depot_speed_mps(0.16);
  tr->set_ideal(false);
  tr->set_patience_s(0);
  tr->set_lane_offset_m(0.12);
  tr->set_depot_radius_m(0.085);
  tr->set_traffic_rules(false);
  s.mutable_physics()->set_contact_passes(1);
  return s;
}

namespace {

constexpr std::size_t kMaxScenarioBytes = 1 << 20;  // the shipped files have a few kilobytes
constexpr int kMaxNesting = 32;                     // a scenario nests 4 levels deep

// Deeper nesting than any scenario has is refused before the parser recurses into it: yaml-cpp
// reports such input as "bad file" or runs out of stack.
void check_nesting(const std::string& text, const std::string& origin) {
  int line = 1, flow = 0;
  std::vector<std::size_t> indents;
  bool line_start = true, in_comment = false;
  std::size_t column = 0;
  char quote = 0;
  for (const char c : text) {
    if (c == '\n') {
      ++line, line_start = true, in_comment = false, column = 0;
      continue;
    }
    if (line_start && c == ' ') {
      ++column;
      continue;
    }
    if (line_start && c != '#') {
      while (!indents.empty() && indents.back() >= column) indents.pop_back();
      indents.push_back(column);
    }
    line_start = false;
    if (in_comment) continue;
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      in_comment = true;
    } else if (c == '[' || c == '{') {
      ++flow;
    } else if ((c == ']' || c == '}') && flow > 0) {
      --flow;
    }
    if (flow + static_cast<int>(indents.size()) > kMaxNesting)
      throw ScenarioError({origin + ":" + std::to_string(line) + ": nested more than " +
                           std::to_string(kMaxNesting) + " levels deep (a scenario needs 4)"});
  }
}

}  // namespace

Scenario parse_scenario_yaml(const std::string& text, const std::string& origin) {
  if (text.size() > kMaxScenarioBytes)
    throw ScenarioError({origin + ": " + std::to_string(text.size()) + " bytes, more than the " +
                         std::to_string(kMaxScenarioBytes) + " a scenario may have"});
  check_nesting(text, origin);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(
        {origin + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg});
  }
  if (root.IsNull())
    throw ScenarioError({origin + ": holds no scenario (the file is empty or only comments)"});
  Scenario s = default_scenario();
  YamlToProto walker(origin);
  walker.message(root, &s, "");
  if (!walker.problems.empty()) throw ScenarioError(walker.problems);
  return s;
}

namespace {

// The whole of a regular file of at most kMaxScenarioBytes (a directory, a device or a pipe is
// refused before anything is read from it).
std::string read_text_file(const std::filesystem::path& p, const std::string& what) {
  const std::string at = p.string() + ": ";
  std::error_code ec;
  const auto st = std::filesystem::status(p, ec);
  if (ec || !std::filesystem::exists(st))
    throw ScenarioError({at + "cannot open " + what + " (no such file)"});
  if (!std::filesystem::is_regular_file(st))
    throw ScenarioError({at + what + " is not a regular file" +
                         (std::filesystem::is_directory(st) ? " (it is a directory)" : "")});
  std::ifstream in(p, std::ios::binary);
  if (!in) throw ScenarioError({at + "cannot open " + what});
  std::string text(kMaxScenarioBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxScenarioBytes)
    throw ScenarioError({at + what + " has more than " + std::to_string(kMaxScenarioBytes) +
                         " bytes (a scenario has a few kilobytes)"});
  return text;
}

YAML::Node read_yaml_file(const std::filesystem::path& p, const std::string& what) {
  const std::string text = read_text_file(p, what);
  check_nesting(text, p.string());
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(
        {p.string() + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg});
  }
}

std::filesystem::path beside(const std::string& scenario_path, const std::string& relative) {
  std::filesystem::path p(relative);
  return p.is_relative() ? std::filesystem::path(scenario_path).parent_path() / p : p;
}

void merge_parameters_file(Scenario& s, const std::filesystem::path& p) {
  const YAML::Node root = read_yaml_file(p, "parameters_file");
  if (!root.IsMap() || !root["parameters"])
    throw ScenarioError({"parameters_file: " + p.string() + " has no parameters: block"});
  scenario::ForagingParameters from_file;
  YamlToProto walker(p.string());
  walker.message(root["parameters"], &from_file, "parameters");
  if (!walker.problems.empty()) throw ScenarioError(walker.problems);
  from_file.MergeFrom(s.parameters());  // the scenario's own values win
  *s.mutable_parameters() = from_file;
}

}  // namespace

void load_parameter_table(Scenario& s, const std::string& folder) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  if (ec || files.empty())
    throw ScenarioError({"parameter_table: no *.yaml parameter sets in " + folder});
  std::sort(files.begin(), files.end());  // a fixed order, whatever the file system's
  s.clear_parameter_sets();
  std::vector<std::string> problems;
  for (const auto& f : files) {
    scenario::ParameterSet set;
    YamlToProto walker(f.string());
    walker.message(read_yaml_file(f, "parameter_table"), &set, "");
    problems.insert(problems.end(), walker.problems.begin(), walker.problems.end());
    if (set.algorithm() == scenario::ALGORITHM_UNSPECIFIED ||
        set.distribution() == scenario::DISTRIBUTION_UNSPECIFIED)
      problems.push_back(f.string() + ": a parameter set needs its algorithm and distribution");
    *s.add_parameter_sets() = set;
  }
  if (!problems.empty()) throw ScenarioError(problems);
  s.clear_parameter_table();  // now held inline: a copy written elsewhere stays complete
}

Scenario load_scenario_file(const std::string& path) {
  Scenario s = parse_scenario_yaml(read_text_file(path, "the scenario file"), path);
  if (!s.parameters_file().empty()) {
    merge_parameters_file(s, beside(path, s.parameters_file()));
    s.clear_parameters_file();  // now held inline: a copy written elsewhere stays complete
  }
  if (!s.parameter_table().empty())
    load_parameter_table(s, beside(path, s.parameter_table()).string());
  return s;
}

std::string algorithm_name(Algorithm a) {
  return lower(scenario::Algorithm_Name(a));
}
std::string distribution_name(Distribution d) {
  return lower(scenario::Distribution_Name(d));
}

std::optional<Algorithm> parse_algorithm(const std::string& name) {
  for (int i = 1; i < scenario::Algorithm_descriptor()->value_count(); ++i) {
    const auto* v = scenario::Algorithm_descriptor()->value(i);
    if (lower(v->name()) == lower(name)) return static_cast<Algorithm>(v->number());
  }
  return std::nullopt;
}

std::optional<Distribution> parse_distribution(const std::string& name) {
  for (int i = 1; i < scenario::Distribution_descriptor()->value_count(); ++i) {
    const auto* v = scenario::Distribution_descriptor()->value(i);
    if (lower(v->name()) == lower(name)) return static_cast<Distribution>(v->number());
  }
  return std::nullopt;
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> out;
  for (int i = 1; i < scenario::Algorithm_descriptor()->value_count(); ++i)
    out.push_back(lower(scenario::Algorithm_descriptor()->value(i)->name()));
  return out;
}

std::vector<std::string> distribution_names() {
  std::vector<std::string> out;
  for (int i = 1; i < scenario::Distribution_descriptor()->value_count(); ++i)
    out.push_back(lower(scenario::Distribution_descriptor()->value(i)->name()));
  return out;
}

void apply_overrides(Scenario& s, const Overrides& o) {
  std::vector<std::string> problems;
  if (o.algorithm) {
    if (auto a = parse_algorithm(*o.algorithm)) {
      s.set_algorithm(*a);
    } else {
      problems.push_back("--algorithm: unknown algorithm '" + *o.algorithm +
                         "' (one of: " + join(algorithm_names(), ", ") + ")");
    }
  }
  if (o.distribution) {
    if (auto d = parse_distribution(*o.distribution)) {
      // Another distribution's tiers would not fit this one: take its preset.
      if (*d != s.resources().distribution()) s.mutable_resources()->clear_clusters();
      s.mutable_resources()->set_distribution(*d);
    } else {
      problems.push_back("--distribution: unknown distribution '" + *o.distribution +
                         "' (one of: " + join(distribution_names(), ", ") + ")");
    }
  }
  if (o.robots) s.mutable_robots()->set_count(*o.robots);
  if (o.depots) {
    s.mutable_depots()->set_count(*o.depots);
    if (s.depots().placement() == scenario::EXPLICIT &&
        s.depots().positions_size() != static_cast<int>(*o.depots)) {
      s.mutable_depots()->set_placement(scenario::UNIFORM);  // a new count needs a new layout
      s.mutable_depots()->clear_positions();
    }
  }
  if (o.duration_s) s.mutable_stop()->set_duration_s(*o.duration_s);
  if (o.seed) s.set_seed(*o.seed);
  if (o.replicates) s.set_replicates(*o.replicates);
  if (o.ideal_transport) s.mutable_transport()->set_ideal(true);
  if (o.traffic_rules) s.mutable_transport()->set_traffic_rules(true);
  if (!problems.empty()) throw ScenarioError(problems);
}

double transport_dock_distance(const Scenario& s, double zone_radius) {
  return zone_radius + s.transport().depot_radius_m() + 0.02;
}

double transport_reach(const Scenario& s, double zone_radius) {
  return std::hypot(transport_dock_distance(s, zone_radius), s.transport().lane_offset_m()) + 0.05;
}

ForagingParams foraging_params(const Scenario& s) {
  ForagingParams p = kCpfaStaticSet;
  switch (s.algorithm()) {
    case scenario::MPFA_DYNAMIC:
    case scenario::MPFA_CENTRAL:
      p = kDynamicMpfaSet;
      break;
    case scenario::MPFA_GLOBAL_STATIC:
    case scenario::MPFA_GLOBAL_DYNAMIC:
      p = kGlobalStaticMpfaSet;
      break;
    default:
      break;
  }
  // The cell's evolved set, then the scenario's own values, each over what came before.
  scenario::ForagingParameters f;
  for (const auto& set : s.parameter_sets())
    if (set.algorithm() == s.algorithm() && set.distribution() == s.resources().distribution())
      f = set.parameters();
  f.MergeFrom(s.parameters());
  if (f.has_probability_of_switching_to_search())
    p.p_switch_to_search = f.probability_of_switching_to_search();
  if (f.has_probability_of_giving_up_search()) p.p_give_up = f.probability_of_giving_up_search();
  if (f.has_uninformed_search_variation_rad()) p.sigma = f.uninformed_search_variation_rad();
  if (f.has_rate_of_informed_search_decay()) p.lambda_id = f.rate_of_informed_search_decay();
  if (f.has_rate_of_site_fidelity()) p.lambda_sf = f.rate_of_site_fidelity();
  if (f.has_rate_of_laying_pheromone()) p.lambda_lp = f.rate_of_laying_pheromone();
  if (f.has_rate_of_pheromone_decay()) p.lambda_pd = f.rate_of_pheromone_decay();
  return p;
}

std::vector<ClusterTier> effective_clusters(const Scenario& s) {
  const auto& r = s.resources();
  std::vector<ClusterTier> tiers;
  auto columns = [](std::uint32_t size) {
    return static_cast<std::uint32_t>(std::ceil(std::sqrt(static_cast<double>(size))));
  };
  if (r.clusters_size() > 0) {
    for (const auto& c : r.clusters())
      tiers.push_back({c.count(), c.size(), c.columns() ? c.columns() : columns(c.size())});
    return tiers;
  }
  const std::uint32_t n = r.count();
  switch (r.distribution()) {
    case scenario::PARTIALLY_CLUSTERED: {
      if (n == 384) return {{8, 16, 4}, {32, 4, 2}, {128, 1, 1}};            // ch. 5.6
      if (n == 128) return {{1, 32, 8}, {2, 16, 4}, {8, 4, 2}, {32, 1, 1}};  // ch. 7.8
      // Otherwise T tiers of sizes 4^(T-1) .. 1, each holding n / T (ch. 3: 64, 16, 4, 1).
      for (std::uint32_t t = 4; t >= 1; --t) {
        const std::uint32_t largest = 1u << (2 * (t - 1));
        if (n % (t * largest) != 0) continue;
        const std::uint32_t share = n / t;
        for (std::uint32_t k = 0; k < t; ++k) {
          const std::uint32_t size = largest >> (2 * k);
          tiers.push_back({share / size, size, columns(size)});
        }
        return tiers;
      }
      return {};
    }
    case scenario::CLUSTERED:
      if (n % 64 == 0 && n > 0) return {{n / 64, 64, 8}};  // ch. 3: 4 x 64, ch. 5: 6 x 64
      return {};
    case scenario::CORNERS:
      if (n % 4 == 0 && n > 0) {
        const std::uint32_t size = n / 4;
        return {{4, size, size % 8 == 0 ? 8 : columns(size)}};  // ch. 7: four 4 x 8 piles
      }
      return {};
    default:
      return {};
  }
}

namespace {

// Well-formed UTF-8 as JSON writers demand it: no overlong forms, surrogates or code points
// above U+10FFFF.
bool valid_utf8(std::string_view t) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(t[k]); };
  for (std::size_t i = 0; i < t.size();) {
    const unsigned char c = byte(i);
    int n = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      n = 1;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 2;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 3;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return false;
    }
    if (t.size() - i <= static_cast<std::size_t>(n)) return false;
    if (byte(i + 1) < lo || byte(i + 1) > hi) return false;
    for (int k = 2; k <= n; ++k)
      if ((byte(i + k) >> 6) != 0x2) return false;
    i += 1 + n;
  }
  return true;
}

// A name becomes file and folder names of the results: one plain component, readable.
std::string name_problem(const std::string& n) {
  if (!valid_utf8(n)) return "is not valid UTF-8";
  if (n.empty() || n.size() > 200) return "must have 1 to 200 bytes";
  if (n == "." || n == "..") return "must not be '.' or '..'";
  for (const unsigned char c : n) {
    if (c == '/' || c == '\\')
      return "must not hold '/' or '\\' (it names files in the output folder)";
    if (c < 0x20 || c == 0x7F) return "must not hold control characters";
  }
  return "";
}

// What is wrong with a scenario, one line per field, in the order the checks run.
struct Problems {
  std::vector<std::string> list;
  void need(bool ok, const std::string& field, const std::string& what) {
    if (!ok) list.push_back(field + ": " + what);
  }
  void positive(double v, const std::string& field) {
    need(std::isfinite(v) && v > 0, field, "must be greater than 0, got " + std::to_string(v));
  }
  void non_negative(double v, const std::string& field) {
    need(std::isfinite(v) && v >= 0, field, "must not be negative, got " + std::to_string(v));
  }
  void probability(double v, const std::string& field) {
    need(std::isfinite(v) && v >= 0 && v <= 1, field,
         "is a probability and must lie in [0, 1], got " + std::to_string(v));
  }
};

void check_identity(const Scenario& s, Problems& p) {
  if (const std::string why = name_problem(s.name()); !why.empty())
    p.list.push_back("name: " + why);
  p.need(valid_utf8(s.description()), "description", "is not valid UTF-8");
  p.need(s.algorithm() != scenario::ALGORITHM_UNSPECIFIED, "algorithm", "must be set");
  p.need(s.replicates() >= 1, "replicates", "must be at least 1");
}

void check_arena(const Scenario& s, Problems& p) {
  const auto& a = s.arena();
  p.positive(a.width_m(), "arena.width_m");
  p.positive(a.height_m(), "arena.height_m");
  p.non_negative(a.forage_inset_m(), "arena.forage_inset_m");
  p.need(a.forage_inset_m() < std::min(a.width_m(), a.height_m()) / 2, "arena.forage_inset_m",
         "leaves no forage area inside the walls");
}

// Sizes and speeds of the robot, and that the swarm fits the floor.
void check_robot_body(const Scenario& s, Problems& p) {
  const auto& a = s.arena();
  const auto& r = s.robots();
  p.need(r.count() >= 1, "robots.count", "must be at least 1");
  p.need(r.count() <= 100000, "robots.count", "must be at most 100000");
  p.positive(r.radius_m(), "robots.radius_m");
  // Discs cannot cover more than a hexagonal packing does (pi / sqrt(12) of the floor).
  const double floor_area = a.width_m() * a.height_m();
  const double bodies = r.count() * kPi * r.radius_m() * r.radius_m();
  p.need(!(bodies > kPi / std::sqrt(12.0) * floor_area), "robots.count",
         std::to_string(r.count()) + " robots of radius " + shortest(r.radius_m()) +
             " m do not fit a " + shortest(a.width_m()) + " x " + shortest(a.height_m()) +
             " m arena");
  p.positive(r.forward_speed_mps(), "robots.forward_speed_mps");
  p.positive(r.rotation_speed_radps(), "robots.rotation_speed_radps");
  p.positive(r.search_step_m(), "robots.search_step_m");
  p.positive(r.resource_sensing_radius_m(), "robots.resource_sensing_radius_m");
  p.positive(r.pickup_radius_m(), "robots.pickup_radius_m");
  p.non_negative(r.collision_sensing_radius_m(), "robots.collision_sensing_radius_m");
  p.non_negative(r.avoidance_step_m(), "robots.avoidance_step_m");
  p.non_negative(r.density_radius_m(), "robots.density_radius_m");
  p.positive(r.target_tolerance_m(), "robots.target_tolerance_m");
  p.positive(r.angle_tolerance_rad(), "robots.angle_tolerance_rad");
  p.positive(r.depot_reply_timeout_s(), "robots.depot_reply_timeout_s");
}

// The rules a robot follows (docs/model.md) and where it starts.
void check_robot_rules(const Scenario& s, Problems& p) {
  const auto& a = s.arena();
  const auto& r = s.robots();
  p.need(r.collision_rule() != scenario::COLLISION_RULE_UNSPECIFIED, "robots.collision_rule",
         "must be proximity, cone or iant");
  p.need(r.avoidance_cone_deg() > 0 && r.avoidance_cone_deg() < 180, "robots.avoidance_cone_deg",
         "must be above 0 and below 180");
  p.non_negative(r.avoidance_delay_min_s(), "robots.avoidance_delay_min_s");
  p.non_negative(r.informed_trip_patience(), "robots.informed_trip_patience");
  p.non_negative(r.search_step_patience(), "robots.search_step_patience");
  p.non_negative(r.start_square_m(), "robots.start_square_m");
  p.non_negative(r.central_start_square_m(), "robots.central_start_square_m");
  p.need(r.start_square_m() < std::min(a.width_m(), a.height_m()), "robots.start_square_m",
         "must be smaller than the arena");
  p.need(r.informed_turn() != scenario::INFORMED_TURN_UNSPECIFIED, "robots.informed_turn",
         "must be research_code or eq_5_2");
  p.need(r.density_count() != scenario::DENSITY_COUNT_UNSPECIFIED, "robots.density_count",
         "must be around_robot or around_resource");
  p.need(r.search_steps() != scenario::SEARCH_STEPS_UNSPECIFIED, "robots.search_steps",
         "must be timed or on_arrival");
  p.need(r.avoidance_delay_max_s() >= r.avoidance_delay_min_s(), "robots.avoidance_delay_max_s",
         "must be at least robots.avoidance_delay_min_s");
}

// Explicit zones inside the arena; uniform ones fit their cells.
void check_depot_sites(const Scenario& s, Problems& p) {
  const auto& a = s.arena();
  const auto& d = s.depots();
  if (d.placement() == scenario::EXPLICIT) {
    p.need(d.positions_size() == static_cast<int>(d.count()), "depots.positions",
           "lists " + std::to_string(d.positions_size()) + " positions for depots.count " +
               std::to_string(d.count()));
    for (int i = 0; i < d.positions_size(); ++i) {
      const auto& q = d.positions(i);
      p.need(std::abs(q.x()) + d.radius_m() <= a.width_m() / 2 &&
                 std::abs(q.y()) + d.radius_m() <= a.height_m() / 2,
             "depots.positions[" + std::to_string(i) + "]",
             "zone (" + std::to_string(q.x()) + ", " + std::to_string(q.y()) +
                 ") lies outside the arena");
    }
  } else if (d.count() >= 1) {
    // Uniform cells must be wider than a zone.
    const double cell = std::min(a.width_m(), a.height_m()) / std::ceil(std::sqrt(d.count()));
    p.need(2 * d.radius_m() < cell, "depots.radius_m",
           "zones of radius " + std::to_string(d.radius_m()) + " do not fit " +
               std::to_string(d.count()) + " uniform cells of the arena");
  }
}

void check_depots(const Scenario& s, Problems& p) {
  const auto& d = s.depots();
  p.need(d.count() >= 1, "depots.count", "must be at least 1");
  p.need(d.count() <= 10000, "depots.count", "must be at most 10000");
  p.positive(d.radius_m(), "depots.radius_m");
  p.non_negative(d.marker_radius_m(), "depots.marker_radius_m");
  p.need(d.marker_radius_m() < d.radius_m(), "depots.marker_radius_m",
         "must be smaller than depots.radius_m, or robots could never deliver");
  p.non_negative(d.clear_radius_m(), "depots.clear_radius_m");
  p.need(d.cpfa_nest() != scenario::CPFA_NEST_UNSPECIFIED, "depots.cpfa_nest",
         "must be total_area or one_zone");
  p.need(d.placement() != scenario::DEPOT_PLACEMENT_UNSPECIFIED, "depots.placement", "must be set");
  check_depot_sites(s, p);
}

// The cluster tiers hold resources.count and each cluster fits the forage area.
void check_clusters(const Scenario& s, double usable_w, double usable_h, Problems& p) {
  const auto& res = s.resources();
  const auto tiers = effective_clusters(s);
  if (tiers.empty()) {
    p.need(false, "resources.clusters",
           "no preset for " + std::to_string(res.count()) + " " +
               distribution_name(res.distribution()) + " resources: list the tiers");
    return;
  }
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < tiers.size(); ++i) {
    const auto& t = tiers[i];
    const std::string f = "resources.clusters[" + std::to_string(i) + "]";
    p.need(t.count >= 1 && t.size >= 1, f, "count and size must be at least 1");
    total += std::uint64_t(t.count) * t.size;
    if (t.columns == 0) continue;
    const double side_x = (t.columns - 1) * res.grid_spacing_m();
    const double side_y = ((t.size + t.columns - 1) / t.columns - 1) * res.grid_spacing_m();
    p.need(side_x < usable_w && side_y < usable_h, f,
           "a cluster of " + std::to_string(t.size) + " does not fit the forage area");
  }
  p.need(total == res.count(), "resources.clusters",
         "hold " + std::to_string(total) + " resources but resources.count is " +
             std::to_string(res.count()));
}

void check_resources(const Scenario& s, Problems& p) {
  const auto& a = s.arena();
  const auto& d = s.depots();
  const auto& res = s.resources();
  p.need(res.distribution() != scenario::DISTRIBUTION_UNSPECIFIED, "resources.distribution",
         "must be set");
  p.positive(res.radius_m(), "resources.radius_m");
  p.positive(res.grid_spacing_m(), "resources.grid_spacing_m");
  p.need(res.grid_spacing_m() >= 2 * res.radius_m(), "resources.grid_spacing_m",
         "must be at least 2 x resources.radius_m so that resources do not overlap");
  const double usable_w = a.width_m() - 2 * (a.forage_inset_m() + 2 * res.radius_m());
  const double usable_h = a.height_m() - 2 * (a.forage_inset_m() + 2 * res.radius_m());
  const double usable = std::max(0.0, usable_w) * std::max(0.0, usable_h);
  const double zones = d.count() * kPi * std::pow(d.radius_m() + res.radius_m(), 2);
  const double fits = std::floor(std::max(0.0, usable - zones) / area_per_resource(res.radius_m()));
  p.need(res.count() <= fits, "resources.count",
         std::to_string(res.count()) + " resources do not fit the forage area (at most about " +
             shortest(fits) + ")");
  p.need(res.count() >= 1, "resources.count", "must be at least 1");
  const bool clustered = res.count() >= 1 && (res.distribution() == scenario::PARTIALLY_CLUSTERED ||
                                              res.distribution() == scenario::CLUSTERED ||
                                              res.distribution() == scenario::CORNERS);
  if (clustered) check_clusters(s, usable_w, usable_h, p);
  if (res.distribution() == scenario::EDGES) {
    p.positive(res.edge_inset_m(), "resources.edge_inset_m");
    p.need(2 * res.edge_inset_m() < std::min(a.width_m(), a.height_m()), "resources.edge_inset_m",
           "puts the lines outside the arena");
  }
  if (res.distribution() == scenario::CORNERS)
    p.positive(res.corner_inset_m(), "resources.corner_inset_m");
}

void check_parameters(const Scenario& s, Problems& p) {
  const ForagingParams fp = foraging_params(s);
  p.probability(fp.p_switch_to_search, "parameters.probability_of_switching_to_search");
  p.probability(fp.p_give_up, "parameters.probability_of_giving_up_search");
  p.need(std::isfinite(fp.sigma) && fp.sigma >= 0 && fp.sigma <= kTwoPi,
         "parameters.uninformed_search_variation_rad", "must lie in [0, 2 pi] radians");
  p.non_negative(fp.lambda_id, "parameters.rate_of_informed_search_decay");
  p.non_negative(fp.lambda_sf, "parameters.rate_of_site_fidelity");
  p.non_negative(fp.lambda_lp, "parameters.rate_of_laying_pheromone");
  p.non_negative(fp.lambda_pd, "parameters.rate_of_pheromone_decay");
}

// mpfa_explosion and mpfa_t: the regions' tree and its delivery depots (ch. 6).
void check_transport(const Scenario& s, Problems& p) {
  const auto& a = s.arena();
  const auto& t = s.transport();
  std::uint32_t n = t.regions();
  while (n > 1 && n % 4 == 0) n /= 4;
  p.need(t.regions() >= 1 && n == 1, "transport.regions",
         "must be a power of 4 (1, 4, 16, 64, 256), got " + std::to_string(t.regions()));
  p.need(t.regions() <= 4096, "transport.regions", "must be at most 4096");
  p.need(a.width_m() == a.height_m(), "arena", "must be square for a transport network");
  p.positive(t.base_capacity(), "transport.base_capacity");
  p.positive(t.depot_speed_mps(), "transport.depot_speed_mps");
  p.non_negative(t.patience_s(), "transport.patience_s");
  p.non_negative(t.lane_offset_m(), "transport.lane_offset_m");
  p.positive(t.depot_radius_m(), "transport.depot_radius_m");
  p.need(t.lane_offset_m() >= t.depot_radius_m(), "transport.lane_offset_m",
         "must be at least transport.depot_radius_m, so that the two directions pass");
  p.need(!(t.traffic_rules() && t.ideal()), "transport.traffic_rules",
         "applies to solid delivery depots; with transport.ideal they pass through everything");
  p.need(s.robots().count() >= t.regions(), "robots.count",
         "must be at least one robot per region");
  const double region = a.width_m() / std::sqrt(static_cast<double>(t.regions()));
  p.need(2 * s.depots().radius_m() < region / 2, "depots.radius_m",
         "zones do not fit their regions");
}

// What only some algorithms read.
void check_algorithm(const Scenario& s, Problems& p) {
  const auto alg = s.algorithm();
  const auto& d = s.depots();
  if (alg == scenario::MPFA_EXPLOSION || alg == scenario::MPFA_T) check_transport(s, p);
  if (alg == scenario::MPFA_DYNAMIC || alg == scenario::MPFA_GLOBAL_DYNAMIC ||
      alg == scenario::MPFA_CENTRAL)
    p.positive(d.speed_mps(), "depots.speed_mps");
  if (alg == scenario::MPFA_CENTRAL) {
    p.need(d.capacity() >= 1, "depots.capacity", "must be at least 1 for mpfa_central");
    p.positive(d.central_radius_m(), "depots.central_radius_m");
    p.positive(d.transport_speed_mps(), "depots.transport_speed_mps");
  }
  if (alg == scenario::DDSA) p.positive(s.ddsa().gap_m(), "ddsa.gap_m");
}

void check_obstacles(const Scenario& s, Problems& p) {
  const double half_w = s.arena().width_m() / 2, half_h = s.arena().height_m() / 2;
  const auto& d = s.depots();
  for (int i = 0; i < s.obstacles_size(); ++i) {
    const auto& o = s.obstacles(i);
    const std::string f = "obstacles[" + std::to_string(i) + "]";
    p.positive(o.width_m(), f + ".width_m");
    p.positive(o.height_m(), f + ".height_m");
    p.need(std::abs(o.centre().x()) + o.width_m() / 2 < half_w &&
               std::abs(o.centre().y()) + o.height_m() / 2 < half_h,
           f, "lies outside the arena");
    // Zones must stay reachable: an obstacle may not cover a uniform or explicit depot site,
    // nor the central nest.
    const double cx = o.centre().x(), cy = o.centre().y();
    const double dx = std::max(0.0, std::abs(cx) - o.width_m() / 2);
    const double dy = std::max(0.0, std::abs(cy) - o.height_m() / 2);
    p.need(std::hypot(dx, dy) >
               d.radius_m() * std::sqrt(std::max<double>(1, d.count())) + s.robots().radius_m() * 4,
           f, "covers or crowds the central nest: keep it clear of the arena centre");
  }
}

// Physics, the stop rule, the metric, noise and the radio.
void check_run(const Scenario& s, Problems& p) {
  p.need(s.physics().contact_passes() >= 1 && s.physics().contact_passes() <= 64,
         "physics.contact_passes", "must lie in [1, 64]");
  p.positive(s.stop().duration_s(), "stop.duration_s");
  p.probability(s.stop().collected_fraction(), "stop.collected_fraction");
  p.need(s.metrics().fraction() > 0 && s.metrics().fraction() <= 1, "metrics.fraction",
         "must lie in (0, 1]");
  p.need(s.metrics().collected() != scenario::COLLECTED_COUNT_UNSPECIFIED, "metrics.collected",
         "must be delivered or picked_up");
  p.non_negative(s.noise().odometry_error(), "noise.odometry_error");
  p.positive(s.radio().communication_radius_m(), "radio.communication_radius_m");
  p.need(s.radio().communication_radius_m() >= s.depots().radius_m() + s.robots().radius_m(),
         "radio.communication_radius_m",
         "must reach at least a zone's edge (depots.radius_m + robots.radius_m) so that robots "
         "at a depot can talk to it");
  p.positive(s.radio().depot_status_period_s(), "radio.depot_status_period_s");
  p.need(s.radio().liveliness_lease_s() >= 0.1 && s.radio().liveliness_lease_s() <= 600,
         "radio.liveliness_lease_s", "must lie in [0.1, 600] seconds");
}

// The fault schedule, and the clock it runs on.
void check_time(const Scenario& s, Problems& p) {
  fault_schedule(s, &p.list);
  for (int i = 0; i < s.faults_size(); ++i)
    p.need(!(s.faults(i).at_s() >= s.stop().duration_s()), "faults[" + std::to_string(i) + "].at_s",
           "is after the run ends (stop.duration_s)");
  const double hz = s.timing().tick_rate_hz();
  p.need(std::isfinite(hz) && hz > 0 && hz <= 1000, "timing.tick_rate_hz", "must lie in (0, 1000]");
  p.need(hz > 0 && s.timing().probability_check_period_s() * hz >= 1 - 1e-9,
         "timing.probability_check_period_s", "must be at least one tick");
  p.need(s.timing().informed_decay_clock() != scenario::INFORMED_DECAY_CLOCK_UNSPECIFIED,
         "timing.informed_decay_clock", "must be set");
  p.need(hz > 0 && s.stop().duration_s() * hz < 4.0e9, "stop.duration_s",
         "is more ticks than a run can count");
}

}  // namespace

std::vector<std::string> validate(const Scenario& s) {
  Problems p;
  for (const auto check :
       {check_identity, check_arena, check_robot_body, check_robot_rules, check_depots,
        check_resources, check_parameters, check_algorithm, check_obstacles, check_run, check_time})
    check(s, p);
  return p.list;
}

void check(const Scenario& s) {
  auto problems = validate(s);
  if (!problems.empty()) throw ScenarioError(problems);
}

Scenario with_effective_parameters(const Scenario& s) {
  Scenario out = s;
  const ForagingParams p = foraging_params(s);
  auto* f = out.mutable_parameters();
  f->set_probability_of_switching_to_search(p.p_switch_to_search);
  f->set_probability_of_giving_up_search(p.p_give_up);
  f->set_uninformed_search_variation_rad(p.sigma);
  f->set_rate_of_informed_search_decay(p.lambda_id);
  f->set_rate_of_site_fidelity(p.lambda_sf);
  f->set_rate_of_laying_pheromone(p.lambda_lp);
  f->set_rate_of_pheromone_decay(p.lambda_pd);
  return out;
}

std::string to_yaml(const Scenario& s) {
  YAML::Emitter out;
  emit(out, s);
  return std::string(out.c_str()) + "\n";
}

}  // namespace swarm
