// Fast DDS 2.9 backend of Port: fastddsgen types, per-topic QoS, a custom content filter for
// the radio topics (no TypeObject, so Cyclone peers accept our type announcements).
#include <fastrtps/utils/IPLocator.h>

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <stdexcept>

#include "swarmPubSubTypes.h"
#include "transport/dds/port.hpp"

namespace swarm::transport::dds {
namespace {

namespace fd = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// --- conversions between core structs and the generated types ---------------------------------

::swarmdds::Vec2 to_fast(const swarm::Vec2& v) {
  ::swarmdds::Vec2 o;
  o.x(v.x());
  o.y(v.y());
  return o;
}
swarm::Vec2 from_fast(const ::swarmdds::Vec2& v) {
  return {v.x(), v.y()};
}

::swarmdds::Waypoint to_fast(const Waypoint& w) {
  ::swarmdds::Waypoint o;
  o.position(to_fast(w.position));
  o.strength(w.strength);
  o.density(w.density);
  return o;
}
::swarmdds::DepotNews to_fast(const DepotNews& n) {
  ::swarmdds::DepotNews o;
  o.depot(n.depot);
  o.tick(n.tick);
  o.alive(n.alive);
  return o;
}
DepotNews from_fast(const ::swarmdds::DepotNews& n) {
  return {n.depot(), n.tick(), n.alive()};
}

Waypoint from_fast(const ::swarmdds::Waypoint& w) {
  return {from_fast(w.position()), w.strength(), w.density()};
}

::swarmdds::Sense to_fast(const Sense& s) {
  ::swarmdds::Sense o;
  o.body(s.body);
  o.tick(s.tick);
  o.position(to_fast(s.position));
  o.heading(s.heading);
  o.radio_position(to_fast(s.radio_position));
  o.carrying(s.carrying);
  o.carried_density(s.carried_density);
  o.load(s.load);
  o.has_oracle_goal(s.has_oracle_goal);
  o.oracle_goal(to_fast(s.oracle_goal));
  for (const auto& r : s.resources) {
    ::swarmdds::SensedResource x;
    x.id(r.id);
    x.position(to_fast(r.position));
    o.resources().push_back(x);
  }
  for (const auto& n : s.neighbors) {
    ::swarmdds::Neighbor x;
    x.offset(to_fast(n.offset));
    o.neighbors().push_back(x);
  }
  for (const auto& b : s.beacons) {
    ::swarmdds::Beacon x;
    x.depot(b.depot);
    x.position(to_fast(b.position));
    x.radius(b.radius);
    x.open(b.open);
    o.beacons().push_back(x);
  }
  o.proximity().assign(s.proximity.begin(), s.proximity.end());
  for (const auto& m : s.manifest) {
    ::swarmdds::RadioCount x;
    x.sender(m.sender);
    x.pheromones(m.counts[0]);
    x.depot_status(m.counts[1]);
    o.manifest().push_back(x);
  }
  return o;
}
Sense from_fast(const ::swarmdds::Sense& s) {
  Sense o;
  o.body = s.body();
  o.tick = s.tick();
  o.position = from_fast(s.position());
  o.heading = s.heading();
  o.radio_position = from_fast(s.radio_position());
  o.carrying = s.carrying();
  o.carried_density = s.carried_density();
  o.load = s.load();
  o.has_oracle_goal = s.has_oracle_goal();
  o.oracle_goal = from_fast(s.oracle_goal());
  for (const auto& r : s.resources()) o.resources.push_back({r.id(), from_fast(r.position())});
  for (const auto& n : s.neighbors()) o.neighbors.push_back({from_fast(n.offset())});
  for (const auto& b : s.beacons())
    o.beacons.push_back({b.depot(), from_fast(b.position()), b.radius(), b.open()});
  for (double r : s.proximity()) o.proximity.push_back(r);
  for (const auto& m : s.manifest())
    o.manifest.push_back({m.sender(), {m.pheromones(), m.depot_status()}});
  return o;
}

::swarmdds::Command to_fast(const Command& c) {
  ::swarmdds::Command o;
  o.body(c.body);
  o.tick(c.tick);
  o.linear_speed(c.linear_speed);
  o.angular_speed(c.angular_speed);
  o.pickup(c.pickup);
  o.resource(c.resource);
  o.drop(c.drop);
  o.activity(static_cast<::swarmdds::Activity>(c.activity));
  o.goal_seq(c.goal_seq);
  o.goal_remembered(c.goal_remembered);
  o.depot(c.depot);
  o.goal(to_fast(c.goal));
  for (const auto& s : c.sends) {
    ::swarmdds::RadioSend x;
    x.to(s.to);
    x.pheromones(s.counts[0]);
    x.depot_status(s.counts[1]);
    o.sends().push_back(x);
  }
  return o;
}
Command from_fast(const ::swarmdds::Command& c) {
  Command o;
  o.body = c.body();
  o.tick = c.tick();
  o.linear_speed = c.linear_speed();
  o.angular_speed = c.angular_speed();
  o.pickup = c.pickup();
  o.resource = c.resource();
  o.drop = c.drop();
  o.activity = wire_enum<Activity>(c.activity());
  o.goal_seq = c.goal_seq();
  o.goal_remembered = c.goal_remembered();
  o.depot = c.depot();
  o.goal = from_fast(c.goal());
  for (const auto& s : c.sends()) o.sends.push_back({s.to(), {s.pheromones(), s.depot_status()}});
  return o;
}

::swarmdds::Pheromone to_fast(const Pheromone& p) {
  ::swarmdds::Pheromone o;
  o.sender(p.sender);
  o.tick(p.tick);
  o.to(p.to);
  o.seq(p.seq);
  o.sender_position(to_fast(p.sender_position));
  o.kind(static_cast<::swarmdds::PheromoneKind>(p.kind));
  o.request(p.request);
  o.has_sighting(p.has_sighting);
  o.sighting(to_fast(p.sighting));
  for (const auto& w : p.waypoints) o.waypoints().push_back(to_fast(w));
  for (const auto& n : p.news) o.news().push_back(to_fast(n));
  return o;
}
Pheromone from_fast(const ::swarmdds::Pheromone& p) {
  Pheromone o;
  o.sender = p.sender();
  o.tick = p.tick();
  o.to = p.to();
  o.seq = p.seq();
  o.sender_position = from_fast(p.sender_position());
  o.kind = wire_enum<PheromoneKind>(p.kind());
  o.request = p.request();
  o.has_sighting = p.has_sighting();
  o.sighting = from_fast(p.sighting());
  for (const auto& w : p.waypoints()) o.waypoints.push_back(from_fast(w));
  for (const auto& n : p.news()) o.news.push_back(from_fast(n));
  return o;
}

::swarmdds::DepotStatus to_fast(const DepotStatus& d) {
  ::swarmdds::DepotStatus o;
  o.depot(d.depot);
  o.tick(d.tick);
  o.seq(d.seq);
  o.sender_position(to_fast(d.sender_position));
  o.position(to_fast(d.position));
  o.radius(d.radius);
  o.load(d.load);
  o.waypoints(d.waypoints);
  for (const auto& n : d.news) o.news().push_back(to_fast(n));
  return o;
}
DepotStatus from_fast(const ::swarmdds::DepotStatus& d) {
  DepotStatus o{d.tick(),
                d.depot(),
                d.seq(),
                from_fast(d.sender_position()),
                from_fast(d.position()),
                d.radius(),
                d.load(),
                d.waypoints(),
                {}};
  for (const auto& n : d.news()) o.news.push_back(from_fast(n));
  return o;
}

::swarmdds::Pose to_fast(const Pose& p) {
  ::swarmdds::Pose o;
  o.body(p.body);
  o.tick(p.tick);
  o.position(to_fast(p.position));
  o.heading(p.heading);
  o.activity(static_cast<::swarmdds::Activity>(p.activity));
  o.carrying(p.carrying);
  return o;
}
Pose from_fast(const ::swarmdds::Pose& p) {
  return {p.tick(),
          p.body(),
          from_fast(p.position()),
          p.heading(),
          wire_enum<Activity>(p.activity()),
          p.carrying()};
}

::swarmdds::Clock to_fast(const Clock& c) {
  ::swarmdds::Clock o;
  o.tick(c.tick);
  o.sim_time_s(c.sim_time_s);
  o.phase(static_cast<::swarmdds::RunPhase>(c.phase));
  return o;
}
Clock from_fast(const ::swarmdds::Clock& c) {
  return {c.tick(), c.sim_time_s(), wire_enum<RunPhase>(c.phase())};
}

// --- the radio content filter ----------------------------------------------------------------

constexpr const char* kFilterClass = "SWARM_RADIO_RANGE";

// Evaluates RadioFilter on the serialized sample. Parameters: self key, centre x, centre y,
// half extent. Runs on the writer side when the writer's participant has this factory (every
// Fast DDS participant here does), else on the reader side.
template <class FastType, class PubSub, class Core>
class RadioContentFilter final : public fd::IContentFilter {
 public:
  void set(const RadioFilter& f) {
    std::lock_guard<std::mutex> lock(mu_);
    filter_ = f;
  }
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                const GUID_t&) const override {
    FastType sample;
    PubSub type;
    if (!type.deserialize(const_cast<SerializedPayload*>(&payload), &sample)) return false;
    const Core c = from_fast(sample);
    std::lock_guard<std::mutex> lock(mu_);
    return filter_.pass(c.tick, to_of(c), c.sender_position);
  }

 private:
  static BodyKey to_of(const Pheromone& p) { return p.to; }
  static BodyKey to_of(const DepotStatus&) { return kBroadcast; }
  mutable std::mutex mu_;
  RadioFilter filter_;
};

using PheromoneFilter =
    RadioContentFilter<::swarmdds::Pheromone, ::swarmdds::PheromonePubSubType, Pheromone>;
using DepotStatusFilter =
    RadioContentFilter<::swarmdds::DepotStatus, ::swarmdds::DepotStatusPubSubType, DepotStatus>;

bool parse_filter(const fd::IContentFilterFactory::ParameterSeq& p, RadioFilter& f) {
  if (p.length() != 4) return false;
  try {
    f.self = static_cast<BodyKey>(std::stoul(p[0]));
    f.cx = std::stod(p[1]);
    f.cy = std::stod(p[2]);
    f.half = std::stod(p[3]);
  } catch (...) {
    return false;
  }
  return true;
}

class RadioFilterFactory final : public fd::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char*, const char* type_name, const fd::TopicDataType*,
                                     const char*, const ParameterSeq& params,
                                     fd::IContentFilter*& instance) override {
    RadioFilter f;
    if (!parse_filter(params, f)) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    const std::string type(type_name);
    if (type == "swarmdds::Pheromone") {
      if (instance == nullptr) instance = new PheromoneFilter();
      static_cast<PheromoneFilter*>(instance)->set(f);
    } else if (type == "swarmdds::DepotStatus") {
      if (instance == nullptr) instance = new DepotStatusFilter();
      static_cast<DepotStatusFilter*>(instance)->set(f);
    } else {
      return ReturnCode_t::RETCODE_UNSUPPORTED;
    }
    return ReturnCode_t::RETCODE_OK;
  }
  ReturnCode_t delete_content_filter(const char*, fd::IContentFilter* instance) override {
    // IContentFilter has no virtual destructor: delete through the concrete type.
    if (auto* p = dynamic_cast<PheromoneFilter*>(instance)) {
      delete p;
    } else if (auto* d = dynamic_cast<DepotStatusFilter*>(instance)) {
      delete d;
    }
    return ReturnCode_t::RETCODE_OK;
  }
};

RadioFilterFactory& filter_factory() {
  static RadioFilterFactory factory;
  return factory;
}

std::vector<std::string> filter_params(const RadioFilter& f) {
  char x[40], y[40], h[40];
  std::snprintf(x, sizeof x, "%.17g", f.cx);
  std::snprintf(y, sizeof y, "%.17g", f.cy);
  std::snprintf(h, sizeof h, "%.17g", f.half);
  return {std::to_string(f.self), x, y, h};
}

// Fast DDS starts on its defaults when the profile does not parse (it only logs the error): a
// participant on unknown ports and transports would then wait out discovery. Asking for the
// file again returns the parse's verdict (a file that parsed is not parsed twice).
void check_profile(fd::DomainParticipantFactory& factory) {
  const char* file = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  if (file == nullptr || *file == '\0') return;
  if (factory.load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error(std::string("Fast DDS: the profile ") + file +
                             " could not be read or parsed (see the log above)");
}

// --- the port --------------------------------------------------------------------------------

class FastPort final : public Port, public fd::DataReaderListener, public fd::DataWriterListener {
 public:
  explicit FastPort(const PortSpec& spec) : spec_(spec) {
    auto* factory = fd::DomainParticipantFactory::get_instance();
    factory->load_profiles();  // FASTRTPS_DEFAULT_PROFILES_FILE, written by the launcher
    check_profile(*factory);
    fd::DomainParticipantQos pqos = factory->get_default_participant_qos();
    pqos.name(spec.name);
    if (spec.participant_offset > 0 && pqos.wire_protocol().participant_id >= 0)
      pqos.wire_protocol().participant_id += spec.participant_offset;
    if (spec.security)
      for (const auto& [name, value] : fast_security_properties(*spec.security))
        pqos.properties().properties().emplace_back(name, value);
    participant_ = factory->create_participant(spec.domain, pqos);
    if (participant_ == nullptr)
      throw std::runtime_error(spec.security ? "Fast DDS: cannot create a secure participant "
                                               "(its certificate, key, governance or permissions "
                                               "were refused: see the log above)"
                                             : "Fast DDS: cannot create a participant");
    try {
      create_endpoints(spec);
    } catch (...) {  // no destructor runs: the participant would live on, its listener dangling
      participant_->delete_contained_entities();
      factory->delete_participant(participant_);
      throw;
    }
  }

  ~FastPort() override {
    participant_->delete_contained_entities();
    fd::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  void write(const Sense& s) override {
    auto it = sense_writers_.find(s.body);
    if (it == sense_writers_.end())
      throw std::logic_error("no Sense writer for " + body_name(s.body));
    auto x = to_fast(s);
    it->second->write(&x);
  }
  void write(const Command& c) override {
    auto x = to_fast(c);
    command_writer_->write(&x);
  }
  void write(const Pheromone& p) override {
    fd::DataWriter* w = p.kind == PheromoneKind::kVisit ? visit_writer_ : reply_writer_;
    if (w == nullptr) throw std::logic_error("no writer for this kind of Pheromone");
    auto x = to_fast(p);
    w->write(&x);
  }
  void write(const DepotStatus& d) override {
    auto x = to_fast(d);
    status_writer_->write(&x);
  }
  void write(const Pose& p) override {
    auto x = to_fast(p);
    pose_writer_->write(&x);
  }
  void write(const Clock& c) override {
    auto x = to_fast(c);
    clock_writer_->write(&x);
  }
  void write_alive(const Pose& p) override {
    if (alive_writer_ == nullptr) throw std::logic_error("no liveliness-token writer");
    auto x = to_fast(p);
    alive_writer_->write(&x);
  }

  void drain(Arrivals& out) override {
    {
      std::lock_guard<std::mutex> lock(mu_);
      pending_ = false;
      for (const auto& h : lost_handles_) out.alive_writers_lost.push_back(writer_id(h));
      lost_handles_.clear();
    }
    for (auto* r : sense_readers_) take<::swarmdds::Sense>(r, out.senses, &out.sense_from);
    if (command_reader_)
      take<::swarmdds::Command>(command_reader_, out.commands, &out.command_from);
    if (visit_reader_)
      take<::swarmdds::Pheromone>(visit_reader_, out.pheromones, &out.pheromone_from);
    if (reply_reader_)
      take<::swarmdds::Pheromone>(reply_reader_, out.pheromones, &out.pheromone_from);
    if (status_reader_)
      take<::swarmdds::DepotStatus>(status_reader_, out.depot_status, &out.status_from);
    if (pose_reader_) take<::swarmdds::Pose>(pose_reader_, out.poses, nullptr);
    if (clock_reader_) take<::swarmdds::Clock>(clock_reader_, out.clocks, &out.clock_from);
    if (alive_reader_) take<::swarmdds::Pose>(alive_reader_, out.alive, &out.alive_from);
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
    filter_.cx = c.x();
    filter_.cy = c.y();
    filter_.half = half;
    for (auto* t : filtered_topics_) t->set_expression_parameters(filter_params(filter_));
  }

  PortStatus status() override {
    // get_matched_publications is not implemented in Fast DDS 2.9: use the matched statuses.
    PortStatus s;
    s.incompatible_qos = incompatible_.load();
    for (auto [w, kind] : writers_) {
      fd::PublicationMatchedStatus st;
      if (w->get_publication_matched_status(st) == ReturnCode_t::RETCODE_OK)
        s.matched_readers += st.current_count;
    }
    for (auto [r, kind] : readers_) {
      fd::SubscriptionMatchedStatus st;
      if (r->get_subscription_matched_status(st) == ReturnCode_t::RETCODE_OK)
        s.matched_writers += st.current_count;
    }
    return s;
  }

  std::vector<EndpointQos> endpoints() override {
    std::vector<EndpointQos> out;
    for (auto [w, kind] : writers_)
      out.push_back({kind, w->get_topic()->get_name(), true, table_view(w->get_qos())});
    for (auto [r, kind] : readers_) {
      const fd::TopicDescription* d = r->get_topicdescription();
      const auto* cft = dynamic_cast<const fd::ContentFilteredTopic*>(d);
      const std::string name = cft ? cft->get_related_topic()->get_name() : d->get_name();
      out.push_back({kind, name, false, table_view(r->get_qos())});
    }
    return out;
  }

  // Listener callbacks, on Fast DDS's threads.
  void on_data_available(fd::DataReader*) override { notify(); }
  void on_liveliness_changed(fd::DataReader* reader,
                             const fd::LivelinessChangedStatus& st) override {
    if (reader == alive_reader_ && st.not_alive_count_change > 0) {
      std::lock_guard<std::mutex> lock(mu_);
      lost_handles_.push_back(st.last_publication_handle);
    }
    notify();
  }
  void on_requested_incompatible_qos(fd::DataReader*,
                                     const fd::RequestedIncompatibleQosStatus&) override {
    ++incompatible_;
  }
  void on_offered_incompatible_qos(fd::DataWriter*,
                                   const fd::OfferedIncompatibleQosStatus&) override {
    ++incompatible_;
  }

 private:
  // Each endpoint takes its topic's row of the QoS table (transport/dds/qos.hpp).
  void create_endpoints(const PortSpec& spec) {
    participant_->register_content_filter_factory(kFilterClass, &filter_factory());
    publisher_ = participant_->create_publisher(fd::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fd::SUBSCRIBER_QOS_DEFAULT);
    register_type<::swarmdds::SensePubSubType>();
    register_type<::swarmdds::CommandPubSubType>();
    register_type<::swarmdds::PheromonePubSubType>();
    register_type<::swarmdds::DepotStatusPubSubType>();
    register_type<::swarmdds::PosePubSubType>();
    register_type<::swarmdds::ClockPubSubType>();
    filter_.self = spec.radio_self;

    using K = TopicKind;
    for (BodyKey b : spec.sense_writers)
      sense_writers_[b] = make_writer(topic(sense_topic(b), "swarmdds::Sense"), K::kSense);
    for (BodyKey b : spec.sense_readers)
      sense_readers_.push_back(make_reader(topic(sense_topic(b), "swarmdds::Sense"), K::kSense));
    if (spec.write_commands)
      command_writer_ = make_writer(topic(kCommandTopic, "swarmdds::Command"), K::kCommand);
    if (spec.read_commands)
      command_reader_ = make_reader(topic(kCommandTopic, "swarmdds::Command"), K::kCommand);
    if (spec.write_visits)
      visit_writer_ = make_writer(topic(kVisitTopic, "swarmdds::Pheromone"), K::kVisit);
    if (spec.read_visits)
      visit_reader_ = make_reader(filtered(kVisitTopic, "swarmdds::Pheromone"), K::kVisit);
    if (spec.write_replies)
      reply_writer_ = make_writer(topic(kReplyTopic, "swarmdds::Pheromone"), K::kReply);
    if (spec.read_replies)
      reply_reader_ = make_reader(filtered(kReplyTopic, "swarmdds::Pheromone"), K::kReply);
    if (spec.write_depot_status)
      status_writer_ =
          make_writer(topic(kDepotStatusTopic, "swarmdds::DepotStatus"), K::kDepotStatus);
    if (spec.read_depot_status)
      status_reader_ =
          make_reader(filtered(kDepotStatusTopic, "swarmdds::DepotStatus"), K::kDepotStatus);
    if (spec.write_pose) pose_writer_ = make_writer(topic(kPoseTopic, "swarmdds::Pose"), K::kPose);
    if (spec.read_pose) pose_reader_ = make_reader(topic(kPoseTopic, "swarmdds::Pose"), K::kPose);
    if (spec.write_clock)
      clock_writer_ = make_writer(topic(kClockTopic, "swarmdds::Clock"), K::kClock);
    if (spec.read_clock)
      clock_reader_ = make_reader(topic(kClockTopic, "swarmdds::Clock"), K::kClock);
    if (spec.write_alive)
      alive_writer_ = make_writer(topic(kAliveTopic, "swarmdds::Pose"), K::kAlive);
    if (spec.read_alive)
      alive_reader_ = make_reader(topic(kAliveTopic, "swarmdds::Pose"), K::kAlive);
  }

  template <class T>
  void register_type() {
    fd::TypeSupport t(new T());
    t->auto_fill_type_information(false);  // Cyclone rejects Fast DDS's type information
    t->auto_fill_type_object(false);
    t.register_type(participant_);
  }

  fd::Topic* topic(const std::string& name, const char* type) {
    auto it = topics_.find(name);
    if (it != topics_.end()) return it->second;
    fd::Topic* t = participant_->create_topic(name, type, fd::TOPIC_QOS_DEFAULT);
    if (t == nullptr) throw EntityRefused("Fast DDS: cannot create topic " + name);
    topics_[name] = t;
    return t;
  }

  fd::TopicDescription* filtered(const std::string& name, const char* type) {
    fd::Topic* base = topic(name, type);
    auto* cft =
        participant_->create_contentfilteredtopic(topic_name(name + "_in_range", spec_.name), base,
                                                  "range", filter_params(filter_), kFilterClass);
    if (cft == nullptr)
      throw std::runtime_error("Fast DDS: cannot create the range filter on " + name);
    filtered_topics_.push_back(cft);
    return cft;
  }

  static void common(fd::DataWriterQos& q) {
    q.data_sharing().off();  // no shared memory: it leaves /dev/shm files and never crosses vendors
    q.representation().m_value.clear();
    q.representation().m_value.push_back(fd::XCDR_DATA_REPRESENTATION);
    q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  }
  static void common(fd::DataReaderQos& q) {
    q.data_sharing().off();
    q.type_consistency().representation.m_value.clear();
    q.type_consistency().representation.m_value.push_back(fd::XCDR_DATA_REPRESENTATION);
    q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
    // Many keyed peers: the default limit of 10 instances silently drops the rest.
    q.resource_limits().max_instances = 0;
    q.resource_limits().max_samples = 0;
  }
  // A row of the QoS table as a writer's QoS, with the repair timing of this port.
  fd::DataWriterQos writer_qos(const TopicQos& t) const {
    fd::DataWriterQos q = fd::DATAWRITER_QOS_DEFAULT;
    common(q);
    q.reliability().kind = t.reliable && !spec_.best_effort_writers
                               ? fd::RELIABLE_RELIABILITY_QOS
                               : fd::BEST_EFFORT_RELIABILITY_QOS;
    q.durability().kind =
        t.transient_local ? fd::TRANSIENT_LOCAL_DURABILITY_QOS : fd::VOLATILE_DURABILITY_QOS;
    q.history().kind = fd::KEEP_LAST_HISTORY_QOS;
    q.history().depth = t.depth;
    // A lost sample is repaired after the next heartbeat (Fast DDS's default is 3 s, Cyclone's
    // 100 ms). Each costs a datagram and an ACKNACK per reader, lost or not: on loopback, which
    // loses a datagram only when a receive buffer overflows, the launcher asks for 1 s.
    const double repair_s = spec_.repair_period.count() / 1000.0;
    q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(repair_s);
    // No heartbeat with the data once samples leave the history unacknowledged (at hundreds of
    // ticks a second, every sample after the 8th in a heartbeat period): each one asks every
    // reader for an ACKNACK. The periodic heartbeat still repairs losses.
    q.reliable_writer_qos().disable_heartbeat_piggyback = true;
    // A sent sample stays "underway" (NACKs for it ignored) for half the repair period: the
    // default 0 wakes the event thread for every sample to every reliable reader, and each
    // expiry wakes it once per reader.
    q.reliable_writer_qos().times.nackSupressionDuration =
        eprosima::fastrtps::Duration_t(repair_s / 2);
    // A NACK is answered at once (the default waits 5 ms to merge NACKs from several readers).
    q.reliable_writer_qos().times.nackResponseDelay = eprosima::fastrtps::Duration_t(0, 0);
    // Liveliness tokens: manual by topic, asserted by each token (every quarter lease).
    // Automatic liveliness would send a participant message to every peer, not only the world.
    if (t.manual_liveliness) {
      q.liveliness().kind = fd::MANUAL_BY_TOPIC_LIVELINESS_QOS;
      q.liveliness().lease_duration =
          eprosima::fastrtps::Duration_t(spec_.liveliness_lease.count() / 1000.0);
      q.liveliness().announcement_period =
          eprosima::fastrtps::Duration_t(spec_.liveliness_lease.count() / 4000.0);
    }
    return q;
  }
  fd::DataReaderQos reader_qos(const TopicQos& t) const {
    fd::DataReaderQos q = fd::DATAREADER_QOS_DEFAULT;
    common(q);
    q.reliability().kind =
        t.reliable ? fd::RELIABLE_RELIABILITY_QOS : fd::BEST_EFFORT_RELIABILITY_QOS;
    q.durability().kind =
        t.transient_local ? fd::TRANSIENT_LOCAL_DURABILITY_QOS : fd::VOLATILE_DURABILITY_QOS;
    q.history().kind = t.reader_keeps_all ? fd::KEEP_ALL_HISTORY_QOS : fd::KEEP_LAST_HISTORY_QOS;
    q.history().depth = t.depth;
    // Fast DDS 2.9 repeats a reader's first ACKNACK at this period, without backing off, until the
    // writer's first heartbeat: at the default 70 ms, 200 robots that heard of the depots' writers
    // before the depots heard of their readers flooded the depots. The heartbeat brings the data.
    q.reliable_reader_qos().times.initialAcknackDelay =
        eprosima::fastrtps::Duration_t(4 * spec_.repair_period.count() / 1000.0);
    // A heartbeat that shows a gap is NACKed at once (the default waits 5 ms).
    q.reliable_reader_qos().times.heartbeatResponseDelay = eprosima::fastrtps::Duration_t(0, 0);
    if (t.manual_liveliness) {
      q.liveliness().kind = fd::MANUAL_BY_TOPIC_LIVELINESS_QOS;
      q.liveliness().lease_duration =
          eprosima::fastrtps::Duration_t(spec_.liveliness_lease.count() / 1000.0);
    }
    return q;
  }

  fd::DataWriter* make_writer(fd::Topic* t, TopicKind kind) {
    fd::DataWriter* w =
        publisher_->create_datawriter(t, writer_qos(topic_qos(kind, spec_.realtime)), this,
                                      fd::StatusMask::offered_incompatible_qos());
    if (w == nullptr) throw EntityRefused("Fast DDS: cannot create a writer on " + t->get_name());
    writers_.push_back({w, kind});
    return w;
  }
  fd::DataReader* make_reader(fd::TopicDescription* t, TopicKind kind) {
    fd::StatusMask mask = fd::StatusMask::data_available()
                          << fd::StatusMask::liveliness_changed()
                          << fd::StatusMask::requested_incompatible_qos();
    fd::DataReader* r =
        subscriber_->create_datareader(t, reader_qos(topic_qos(kind, spec_.realtime)), this, mask);
    if (r == nullptr) throw EntityRefused("Fast DDS: cannot create a reader on " + t->get_name());
    readers_.push_back({r, kind});
    return r;
  }
  // What the table says, as Fast DDS reports an endpoint's QoS.
  template <class Qos>
  static TopicQos table_view(const Qos& q) {
    TopicQos t;
    t.reliable = q.reliability().kind == fd::RELIABLE_RELIABILITY_QOS;
    t.transient_local = q.durability().kind == fd::TRANSIENT_LOCAL_DURABILITY_QOS;
    t.reader_keeps_all = q.history().kind == fd::KEEP_ALL_HISTORY_QOS;
    t.depth = q.history().depth;
    t.manual_liveliness = q.liveliness().kind == fd::MANUAL_BY_TOPIC_LIVELINESS_QOS;
    return t;
  }

  template <class FastType, class Core>
  void take(fd::DataReader* r, std::vector<Core>& out, std::vector<WriterId>* from) {
    FastType x;
    fd::SampleInfo info;
    while (r->take_next_sample(&x, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      out.push_back(from_fast(x));
      if (from) from->push_back(writer_id(info.publication_handle));
    }
  }
  // The writer's GUID (16 bytes), folded.
  static WriterId writer_id(const eprosima::fastrtps::rtps::InstanceHandle_t& h) {
    WriterId id = 1469598103934665603ull;  // FNV-1a
    for (std::size_t i = 0; i < 16; ++i)
      id = (id ^ static_cast<std::uint8_t>(h.value[i])) * 1099511628211ull;
    return id;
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

  PortSpec spec_;
  fd::DomainParticipant* participant_ = nullptr;
  fd::Publisher* publisher_ = nullptr;
  fd::Subscriber* subscriber_ = nullptr;
  std::map<std::string, fd::Topic*> topics_;
  std::vector<fd::ContentFilteredTopic*> filtered_topics_;
  std::map<BodyKey, fd::DataWriter*> sense_writers_;
  std::vector<fd::DataReader*> sense_readers_;
  fd::DataWriter *command_writer_ = nullptr, *visit_writer_ = nullptr, *reply_writer_ = nullptr,
                 *status_writer_ = nullptr, *pose_writer_ = nullptr, *clock_writer_ = nullptr,
                 *alive_writer_ = nullptr;
  fd::DataReader *command_reader_ = nullptr, *visit_reader_ = nullptr, *reply_reader_ = nullptr,
                 *status_reader_ = nullptr, *pose_reader_ = nullptr, *clock_reader_ = nullptr,
                 *alive_reader_ = nullptr;
  // Every endpoint, with the table row it was made from.
  std::vector<std::pair<fd::DataWriter*, TopicKind>> writers_;
  std::vector<std::pair<fd::DataReader*, TopicKind>> readers_;
  RadioFilter filter_;

  std::mutex mu_;
  std::condition_variable cv_;
  bool pending_ = false;
  std::function<void()> callback_;
  std::vector<eprosima::fastrtps::rtps::InstanceHandle_t> lost_handles_;
  std::atomic<int> incompatible_{0};
};

}  // namespace

std::unique_ptr<Port> make_fast_port(const PortSpec& spec) {
  return std::make_unique<FastPort>(spec);
}

}  // namespace swarm::transport::dds
