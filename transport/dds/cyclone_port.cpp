// Cyclone DDS 0.10 backend of Port: idlc C types, per-topic QoS, reader-side filter functions
// on the radio topics.
#include <dds/dds.h>

#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include "swarm.h"
#include "transport/dds/port.hpp"

namespace swarm::transport::dds {
namespace {

constexpr std::uint32_t kTakeBatch = 64;

swarmdds_Vec2 to_c(const Vec2& v) {
  return {v.x(), v.y()};
}
Vec2 from_c(const swarmdds_Vec2& v) {
  return {v.x, v.y};
}
swarmdds_Waypoint to_c(const Waypoint& w) {
  return {to_c(w.position), w.strength, w.density};
}
Waypoint from_c(const swarmdds_Waypoint& w) {
  return {from_c(w.position), w.strength, w.density};
}
swarmdds_DepotNews to_c(const DepotNews& n) {
  return {n.depot, n.tick, n.alive};
}
DepotNews from_c(const swarmdds_DepotNews& n) {
  return {n.depot, n.tick, n.alive};
}
template <class Seq>
void append_news(const Seq& seq, std::vector<DepotNews>& out) {
  for (std::uint32_t i = 0; i < seq._length; ++i) out.push_back(from_c(seq._buffer[i]));
}

// A C sample whose sequences point into vectors it owns (never released by Cyclone).
template <class Seq, class Elem>
void point(Seq& seq, std::vector<Elem>& v) {
  seq._buffer = v.data();
  seq._length = seq._maximum = static_cast<std::uint32_t>(v.size());
  seq._release = false;
}

struct CSense {
  swarmdds_Sense s{};
  std::vector<swarmdds_SensedResource> resources;
  std::vector<swarmdds_Neighbor> neighbors;
  std::vector<swarmdds_Beacon> beacons;
  std::vector<double> proximity;
  std::vector<swarmdds_RadioCount> manifest;
  explicit CSense(const Sense& x) {
    s.body = x.body;
    s.tick = x.tick;
    s.position = to_c(x.position);
    s.heading = x.heading;
    s.radio_position = to_c(x.radio_position);
    s.carrying = x.carrying;
    s.carried_density = x.carried_density;
    s.load = x.load;
    s.has_oracle_goal = x.has_oracle_goal;
    s.oracle_goal = to_c(x.oracle_goal);
    for (const auto& r : x.resources) resources.push_back({r.id, to_c(r.position)});
    for (const auto& n : x.neighbors) neighbors.push_back({to_c(n.offset)});
    for (const auto& b : x.beacons)
      beacons.push_back({b.depot, to_c(b.position), b.radius, b.open});
    proximity.assign(x.proximity.begin(), x.proximity.end());
    for (const auto& m : x.manifest) manifest.push_back({m.sender, m.counts[0], m.counts[1]});
    point(s.resources, resources);
    point(s.neighbors, neighbors);
    point(s.beacons, beacons);
    point(s.proximity, proximity);
    point(s.manifest, manifest);
  }
};
Sense from_c(const swarmdds_Sense& s) {
  Sense o;
  o.body = s.body;
  o.tick = s.tick;
  o.position = from_c(s.position);
  o.heading = s.heading;
  o.radio_position = from_c(s.radio_position);
  o.carrying = s.carrying;
  o.carried_density = s.carried_density;
  o.load = s.load;
  o.has_oracle_goal = s.has_oracle_goal;
  o.oracle_goal = from_c(s.oracle_goal);
  for (std::uint32_t i = 0; i < s.resources._length; ++i)
    o.resources.push_back({s.resources._buffer[i].id, from_c(s.resources._buffer[i].position)});
  for (std::uint32_t i = 0; i < s.neighbors._length; ++i)
    o.neighbors.push_back({from_c(s.neighbors._buffer[i].offset)});
  for (std::uint32_t i = 0; i < s.beacons._length; ++i) {
    const auto& b = s.beacons._buffer[i];
    o.beacons.push_back({b.depot, from_c(b.position), b.radius, b.open});
  }
  for (std::uint32_t i = 0; i < s.proximity._length; ++i)
    o.proximity.push_back(s.proximity._buffer[i]);
  for (std::uint32_t i = 0; i < s.manifest._length; ++i) {
    const auto& m = s.manifest._buffer[i];
    o.manifest.push_back({m.sender, {m.pheromones, m.depot_status}});
  }
  return o;
}

struct CCommand {
  swarmdds_Command c{};
  std::vector<swarmdds_RadioSend> sends;
  explicit CCommand(const Command& x) {
    c.body = x.body;
    c.tick = x.tick;
    c.linear_speed = x.linear_speed;
    c.angular_speed = x.angular_speed;
    c.pickup = x.pickup;
    c.resource = x.resource;
    c.drop = x.drop;
    c.activity = static_cast<swarmdds_Activity>(x.activity);
    c.goal_seq = x.goal_seq;
    c.goal_remembered = x.goal_remembered;
    c.depot = x.depot;
    c.goal = to_c(x.goal);
    for (const auto& s : x.sends) sends.push_back({s.to, s.counts[0], s.counts[1]});
    point(c.sends, sends);
  }
};
Command from_c(const swarmdds_Command& c) {
  Command o;
  o.body = c.body;
  o.tick = c.tick;
  o.linear_speed = c.linear_speed;
  o.angular_speed = c.angular_speed;
  o.pickup = c.pickup;
  o.resource = c.resource;
  o.drop = c.drop;
  o.activity = wire_enum<Activity>(c.activity);
  o.goal_seq = c.goal_seq;
  o.goal_remembered = c.goal_remembered;
  o.depot = c.depot;
  o.goal = from_c(c.goal);
  for (std::uint32_t i = 0; i < c.sends._length; ++i) {
    const auto& s = c.sends._buffer[i];
    o.sends.push_back({s.to, {s.pheromones, s.depot_status}});
  }
  return o;
}

struct CPheromone {
  swarmdds_Pheromone p{};
  std::vector<swarmdds_Waypoint> waypoints;
  std::vector<swarmdds_DepotNews> news;
  explicit CPheromone(const Pheromone& x) {
    p.sender = x.sender;
    p.tick = x.tick;
    p.to = x.to;
    p.seq = x.seq;
    p.sender_position = to_c(x.sender_position);
    p.kind = static_cast<swarmdds_PheromoneKind>(x.kind);
    p.request = x.request;
    p.has_sighting = x.has_sighting;
    p.sighting = to_c(x.sighting);
    for (const auto& w : x.waypoints) waypoints.push_back(to_c(w));
    point(p.waypoints, waypoints);
    for (const auto& n : x.news) news.push_back(to_c(n));
    point(p.news, news);
  }
};
Pheromone from_c(const swarmdds_Pheromone& p) {
  Pheromone o;
  o.sender = p.sender;
  o.tick = p.tick;
  o.to = p.to;
  o.seq = p.seq;
  o.sender_position = from_c(p.sender_position);
  o.kind = wire_enum<PheromoneKind>(p.kind);
  o.request = p.request;
  o.has_sighting = p.has_sighting;
  o.sighting = from_c(p.sighting);
  for (std::uint32_t i = 0; i < p.waypoints._length; ++i)
    o.waypoints.push_back(from_c(p.waypoints._buffer[i]));
  append_news(p.news, o.news);
  return o;
}

struct CDepotStatus {
  swarmdds_DepotStatus d{};
  std::vector<swarmdds_DepotNews> news;
  explicit CDepotStatus(const DepotStatus& x) {
    d = {x.depot, x.tick,      x.seq, to_c(x.sender_position), to_c(x.position), x.radius,
         x.load,  x.waypoints, {}};
    for (const auto& n : x.news) news.push_back(to_c(n));
    point(d.news, news);
  }
};
DepotStatus from_c(const swarmdds_DepotStatus& d) {
  DepotStatus o{d.tick, d.depot,     d.seq, from_c(d.sender_position), from_c(d.position), d.radius,
                d.load, d.waypoints, {}};
  append_news(d.news, o.news);
  return o;
}
swarmdds_Pose to_c(const Pose& p) {
  return {
      p.body,    p.tick, to_c(p.position), p.heading, static_cast<swarmdds_Activity>(p.activity),
      p.carrying};
}
Pose from_c(const swarmdds_Pose& p) {
  return {p.tick,    p.body, from_c(p.position), p.heading, wire_enum<Activity>(p.activity),
          p.carrying};
}
swarmdds_Clock to_c(const Clock& c) {
  return {c.tick, c.sim_time_s, static_cast<swarmdds_RunPhase>(c.phase)};
}
Clock from_c(const swarmdds_Clock& c) {
  return {c.tick, c.sim_time_s, wire_enum<RunPhase>(c.phase)};
}

// The radio filter, read by Cyclone's receive threads: the centre moves atomically.
struct FilterState {
  BodyKey self = kBroadcast;
  std::atomic<double> half{1e9}, cx{0}, cy{0};
  RadioFilter snapshot() const {
    RadioFilter f;
    f.self = self;
    f.half = half.load(std::memory_order_relaxed);
    f.cx = cx.load(std::memory_order_relaxed);
    f.cy = cy.load(std::memory_order_relaxed);
    return f;
  }
};

bool pheromone_filter(const void* sample, void* arg) {
  const auto* p = static_cast<const swarmdds_Pheromone*>(sample);
  return static_cast<const FilterState*>(arg)->snapshot().pass(p->tick, p->to,
                                                               from_c(p->sender_position));
}
bool status_filter(const void* sample, void* arg) {
  const auto* d = static_cast<const swarmdds_DepotStatus*>(sample);
  return static_cast<const FilterState*>(arg)->snapshot().pass(d->tick, kBroadcast,
                                                               from_c(d->sender_position));
}

void check(dds_entity_t e, const std::string& what) {
  if (e < 0)
    throw std::runtime_error("Cyclone DDS: cannot create " + what + ": " + dds_strretcode(e));
}

// A topic, reader or writer (with DDS Security: refused when its permissions do not grant it).
void check_entity(dds_entity_t e, const std::string& what) {
  if (e < 0) throw EntityRefused("Cyclone DDS: cannot create " + what + ": " + dds_strretcode(e));
}

class CyclonePort final : public Port {
 public:
  explicit CyclonePort(const PortSpec& spec) : spec_(spec) {
    dds_qos_t* qos = nullptr;
    if (spec.security) {
      qos = dds_create_qos();
      for (const auto& [name, value] : cyclone_security_properties(*spec.security))
        dds_qset_prop(qos, name.c_str(), value.c_str());
    }
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(spec.domain), qos, nullptr);
    if (qos != nullptr) dds_delete_qos(qos);
    check(participant_, spec.security ? "a secure participant (its certificate, key, governance "
                                        "or permissions were refused: see the log above)"
                                      : "a participant");
    filter_.self = spec.radio_self;
    listener_ = dds_create_listener(this);
    dds_lset_data_available(listener_, &CyclonePort::on_data);
    dds_lset_liveliness_changed(listener_, &CyclonePort::on_liveliness);
    dds_lset_requested_incompatible_qos(listener_, &CyclonePort::on_requested_incompatible);
    dds_lset_offered_incompatible_qos(listener_, &CyclonePort::on_offered_incompatible);
    try {
      create_endpoints(spec);
    } catch (...) {  // no destructor runs: the participant would live on, its listener dangling
      dds_delete(participant_);
      dds_delete_listener(listener_);
      throw;
    }
  }

  ~CyclonePort() override {
    dds_delete(participant_);
    dds_delete_listener(listener_);
  }

  void write(const Sense& s) override {
    auto it = sense_writers_.find(s.body);
    if (it == sense_writers_.end())
      throw std::logic_error("no Sense writer for " + body_name(s.body));
    CSense c(s);
    dds_write(it->second, &c.s);
  }
  void write(const Command& x) override {
    CCommand c(x);
    dds_write(command_writer_, &c.c);
  }
  void write(const Pheromone& x) override {
    const dds_entity_t w = x.kind == PheromoneKind::kVisit ? visit_writer_ : reply_writer_;
    if (w == 0) throw std::logic_error("no writer for this kind of Pheromone");
    CPheromone c(x);
    dds_write(w, &c.p);
  }
  void write(const DepotStatus& x) override {
    CDepotStatus c(x);
    dds_write(status_writer_, &c.d);
  }
  void write(const Pose& x) override {
    auto c = to_c(x);
    dds_write(pose_writer_, &c);
  }
  void write(const Clock& x) override {
    auto c = to_c(x);
    dds_write(clock_writer_, &c);
  }
  void write_alive(const Pose& x) override {
    if (alive_writer_ == 0) throw std::logic_error("no liveliness-token writer");
    auto c = to_c(x);
    dds_write(alive_writer_, &c);
  }

  void drain(Arrivals& out) override {
    {
      std::lock_guard<std::mutex> lock(mu_);
      pending_ = false;
      for (auto h : lost_handles_) out.alive_writers_lost.push_back(h);
      lost_handles_.clear();
    }
    for (auto r : sense_readers_) take<swarmdds_Sense>(r, out.senses, &out.sense_from);
    if (command_reader_) take<swarmdds_Command>(command_reader_, out.commands, &out.command_from);
    if (visit_reader_) take<swarmdds_Pheromone>(visit_reader_, out.pheromones, &out.pheromone_from);
    if (reply_reader_) take<swarmdds_Pheromone>(reply_reader_, out.pheromones, &out.pheromone_from);
    if (status_reader_)
      take<swarmdds_DepotStatus>(status_reader_, out.depot_status, &out.status_from);
    if (pose_reader_) take<swarmdds_Pose>(pose_reader_, out.poses, nullptr);
    if (clock_reader_) take<swarmdds_Clock>(clock_reader_, out.clocks, &out.clock_from);
    if (alive_reader_) take<swarmdds_Pose>(alive_reader_, out.alive, &out.alive_from);
  }

  void set_data_callback(std::function<void()> callback) override {
    std::lock_guard<std::mutex> lock(mu_);
    callback_ = std::move(callback);
  }

  void wait(std::chrono::microseconds timeout) override {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, timeout, [this] { return pending_; });
  }

  void set_filter(const Vec2& c, double half) override {
    // Widen first, narrow last: a receive thread reading in between sees a superset.
    filter_.half.store(1e9, std::memory_order_relaxed);
    filter_.cx.store(c.x(), std::memory_order_relaxed);
    filter_.cy.store(c.y(), std::memory_order_relaxed);
    filter_.half.store(half, std::memory_order_relaxed);
  }

  std::vector<EndpointQos> endpoints() override {
    std::vector<EndpointQos> out;
    for (auto w : writers_) out.push_back(read_back(w, true));
    for (auto r : readers_) out.push_back(read_back(r, false));
    return out;
  }

  PortStatus status() override {
    PortStatus s;
    s.incompatible_qos = incompatible_.load();
    for (auto w : writers_)
      s.matched_readers += static_cast<int>(dds_get_matched_subscriptions(w, nullptr, 0));
    for (auto r : readers_)
      s.matched_writers += static_cast<int>(dds_get_matched_publications(r, nullptr, 0));
    return s;
  }

 private:
  // Each endpoint takes its topic's row of the QoS table (transport/dds/qos.hpp).
  void create_endpoints(const PortSpec& spec) {
    using K = TopicKind;
    for (BodyKey b : spec.sense_writers)
      sense_writers_[b] = writer(topic(&swarmdds_Sense_desc, sense_topic(b)), K::kSense);
    for (BodyKey b : spec.sense_readers)
      sense_readers_.push_back(reader(topic(&swarmdds_Sense_desc, sense_topic(b)), K::kSense));
    if (spec.write_commands)
      command_writer_ = writer(topic(&swarmdds_Command_desc, kCommandTopic), K::kCommand);
    if (spec.read_commands)
      command_reader_ = reader(topic(&swarmdds_Command_desc, kCommandTopic), K::kCommand);
    if (spec.write_visits)
      visit_writer_ = writer(topic(&swarmdds_Pheromone_desc, kVisitTopic), K::kVisit);
    if (spec.read_visits)
      visit_reader_ =
          reader(filtered(&swarmdds_Pheromone_desc, kVisitTopic, &pheromone_filter), K::kVisit);
    if (spec.write_replies)
      reply_writer_ = writer(topic(&swarmdds_Pheromone_desc, kReplyTopic), K::kReply);
    if (spec.read_replies)
      reply_reader_ =
          reader(filtered(&swarmdds_Pheromone_desc, kReplyTopic, &pheromone_filter), K::kReply);
    if (spec.write_depot_status)
      status_writer_ =
          writer(topic(&swarmdds_DepotStatus_desc, kDepotStatusTopic), K::kDepotStatus);
    if (spec.read_depot_status)
      status_reader_ = reader(
          filtered(&swarmdds_DepotStatus_desc, kDepotStatusTopic, &status_filter), K::kDepotStatus);
    if (spec.write_pose) pose_writer_ = writer(topic(&swarmdds_Pose_desc, kPoseTopic), K::kPose);
    if (spec.read_pose) pose_reader_ = reader(topic(&swarmdds_Pose_desc, kPoseTopic), K::kPose);
    if (spec.write_clock)
      clock_writer_ = writer(topic(&swarmdds_Clock_desc, kClockTopic), K::kClock);
    if (spec.read_clock)
      clock_reader_ = reader(topic(&swarmdds_Clock_desc, kClockTopic), K::kClock);
    if (spec.write_alive)
      alive_writer_ = writer(topic(&swarmdds_Pose_desc, kAliveTopic), K::kAlive);
    if (spec.read_alive) alive_reader_ = reader(topic(&swarmdds_Pose_desc, kAliveTopic), K::kAlive);
  }

  static void on_data(dds_entity_t, void* arg) { static_cast<CyclonePort*>(arg)->notify(); }
  static void on_liveliness(dds_entity_t reader, const dds_liveliness_changed_status_t st,
                            void* arg) {
    auto* self = static_cast<CyclonePort*>(arg);
    if (reader == self->alive_reader_ && st.not_alive_count_change > 0) {
      std::lock_guard<std::mutex> lock(self->mu_);
      self->lost_handles_.push_back(st.last_publication_handle);
    }
    self->notify();
  }
  static void on_requested_incompatible(dds_entity_t, const dds_requested_incompatible_qos_status_t,
                                        void* arg) {
    ++static_cast<CyclonePort*>(arg)->incompatible_;
  }
  static void on_offered_incompatible(dds_entity_t, const dds_offered_incompatible_qos_status_t,
                                      void* arg) {
    ++static_cast<CyclonePort*>(arg)->incompatible_;
  }

  void notify() {
    std::function<void()> cb;
    {
      std::lock_guard<std::mutex> lock(mu_);
      pending_ = true;
      cb = callback_;
    }
    if (cb) {
      cb();
    } else {
      cv_.notify_one();
    }
  }

  dds_entity_t topic(const dds_topic_descriptor_t* desc, const std::string& name) {
    auto it = topics_.find(name);
    if (it != topics_.end()) return it->second;
    const dds_entity_t t = dds_create_topic(participant_, desc, name.c_str(), nullptr, nullptr);
    check_entity(t, "topic " + name);
    topics_[name] = t;
    return t;
  }
  // A topic entity of its own, so that its filter applies to one reader only.
  dds_entity_t filtered(const dds_topic_descriptor_t* desc, const std::string& name,
                        dds_topic_filter_arg_fn fn) {
    const dds_entity_t t = dds_create_topic(participant_, desc, name.c_str(), nullptr, nullptr);
    check_entity(t, "topic " + name);
    dds_set_topic_filter_and_arg(t, fn, &filter_);
    return t;
  }

  // A row of the QoS table as Cyclone QoS. Robots watch no depot's liveliness (only the alive
  // tokens have it): it would heartbeat every robot from every depot, in range or not, four
  // times a lease (agent/live_depots.hpp says how they tell instead).
  dds_qos_t* qos(const TopicQos& t, bool writer) const {
    dds_qos_t* q = dds_create_qos();
    const bool reliable = t.reliable && !(writer && spec_.best_effort_writers);
    dds_qset_reliability(q, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                         DDS_SECS(1));
    if (!writer && t.reader_keeps_all)
      dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
    else
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, t.depth);
    dds_qset_durability(
        q, t.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    dds_qset_resource_limits(q, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
    const dds_data_representation_id_t xcdr1[] = {DDS_DATA_REPRESENTATION_XCDR1};
    dds_qset_data_representation(q, 1, xcdr1);
    // Asserted by the samples (a liveliness token every quarter lease): automatic liveliness
    // would send a participant message to every peer, N^2 in all.
    if (t.manual_liveliness)
      dds_qset_liveliness(q, DDS_LIVELINESS_MANUAL_BY_TOPIC,
                          DDS_MSECS(spec_.liveliness_lease.count()));
    return q;
  }
  dds_entity_t writer(dds_entity_t topic, TopicKind kind) {
    dds_qos_t* q = qos(topic_qos(kind, spec_.realtime), true);
    const dds_entity_t w = dds_create_writer(participant_, topic, q, listener_);
    dds_delete_qos(q);
    check_entity(w, "a writer");
    writers_.push_back(w);
    kinds_[w] = kind;
    return w;
  }
  dds_entity_t reader(dds_entity_t topic, TopicKind kind) {
    dds_qos_t* q = qos(topic_qos(kind, spec_.realtime), false);
    const dds_entity_t r = dds_create_reader(participant_, topic, q, listener_);
    dds_delete_qos(q);
    check_entity(r, "a reader");
    readers_.push_back(r);
    kinds_[r] = kind;
    return r;
  }
  // An endpoint's QoS as Cyclone reports it.
  EndpointQos read_back(dds_entity_t e, bool writer) const {
    EndpointQos out;
    out.kind = kinds_.at(e);
    out.writer = writer;
    char name[256] = "";
    dds_get_name(dds_get_topic(e), name, sizeof name);
    out.topic = name;
    dds_qos_t* q = dds_create_qos();
    dds_get_qos(e, q);
    dds_reliability_kind_t rel;
    dds_duration_t blocking;
    dds_durability_kind_t dur;
    dds_history_kind_t hist;
    int32_t depth = 0;
    dds_liveliness_kind_t live;
    dds_duration_t lease;
    dds_qget_reliability(q, &rel, &blocking);
    dds_qget_durability(q, &dur);
    dds_qget_history(q, &hist, &depth);
    dds_qget_liveliness(q, &live, &lease);
    dds_delete_qos(q);
    out.qos.reliable = rel == DDS_RELIABILITY_RELIABLE;
    out.qos.transient_local = dur == DDS_DURABILITY_TRANSIENT_LOCAL;
    out.qos.reader_keeps_all = hist == DDS_HISTORY_KEEP_ALL;
    out.qos.depth = depth;
    out.qos.manual_liveliness = live == DDS_LIVELINESS_MANUAL_BY_TOPIC;
    return out;
  }

  template <class CType, class Core>
  void take(dds_entity_t r, std::vector<Core>& out, std::vector<WriterId>* from) {
    void* samples[kTakeBatch] = {nullptr};
    dds_sample_info_t infos[kTakeBatch];
    int n;
    while ((n = dds_take(r, samples, infos, kTakeBatch, kTakeBatch)) > 0) {
      for (int i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        out.push_back(from_c(*static_cast<const CType*>(samples[i])));
        if (from) from->push_back(infos[i].publication_handle);
      }
      dds_return_loan(r, samples, n);
      if (n < static_cast<int>(kTakeBatch)) break;
    }
  }

  PortSpec spec_;
  dds_entity_t participant_ = 0;
  dds_listener_t* listener_ = nullptr;
  FilterState filter_;
  std::map<std::string, dds_entity_t> topics_;
  std::map<BodyKey, dds_entity_t> sense_writers_;
  std::vector<dds_entity_t> sense_readers_;
  dds_entity_t command_writer_ = 0, visit_writer_ = 0, reply_writer_ = 0, status_writer_ = 0,
               pose_writer_ = 0, clock_writer_ = 0, alive_writer_ = 0;
  dds_entity_t command_reader_ = 0, visit_reader_ = 0, reply_reader_ = 0, status_reader_ = 0,
               pose_reader_ = 0, clock_reader_ = 0, alive_reader_ = 0;
  std::vector<dds_entity_t> writers_, readers_;
  std::map<dds_entity_t, TopicKind> kinds_;  // the table row each endpoint was made from

  std::mutex mu_;
  std::condition_variable cv_;
  bool pending_ = false;
  std::function<void()> callback_;
  std::vector<dds_instance_handle_t> lost_handles_;
  std::atomic<int> incompatible_{0};
};

}  // namespace

std::unique_ptr<Port> make_cyclone_port(const PortSpec& spec) {
  return std::make_unique<CyclonePort>(spec);
}

}  // namespace swarm::transport::dds
