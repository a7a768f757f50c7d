// DDS links: discovery probes, per-tick completeness from the world's manifests, stamping.
#include "transport/dds/links.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <thread>
#include <utility>

#include "core/validate.hpp"

namespace swarm::transport::dds {
namespace {

using Clock_ = std::chrono::steady_clock;

BodyKey sender_of(const Pheromone& p) {
  return p.sender;
}
BodyKey sender_of(const DepotStatus& d) {
  return d.depot;
}

template <class T>
void sort_by_sender(std::vector<T>& v) {
  std::sort(v.begin(), v.end(), [](const T& a, const T& b) {
    const BodyKey sa = sender_of(a), sb = sender_of(b);
    return sa < sb || (sa == sb && a.seq < b.seq);
  });
}

}  // namespace

const char* mode_name(Mode m) {
  return m == Mode::kLockstep ? "lockstep" : "realtime";
}

// --- who may speak for whom -------------------------------------------------------------------

bool WriterBindings::accept(BodyKey key, WriterId writer, bool hello, bool rebind_on_hello) {
  auto it = writer_of_.find(key);
  if (it == writer_of_.end() || (hello && rebind_on_hello && it->second != writer)) {
    if (it != writer_of_.end()) key_of_.erase(it->second);
    writer_of_[key] = writer;
    key_of_[writer] = key;
    if (auto r = refused_.find({key, writer}); r != refused_.end()) {
      rebound_ += r->second;
      refused_.erase(r);
    }
    return true;
  }
  if (it->second == writer) return true;
  if (auto r = refused_.find({key, writer}); r != refused_.end())
    ++r->second;
  else if (refused_.size() < kMaxPending)
    refused_[{key, writer}] = 1;
  return false;
}

std::uint64_t WriterBindings::take_rebound() {
  return std::exchange(rebound_, 0);
}

namespace {

// A restarted body's samples refused before its new writer was bound were counted as forged.
void settle_rebinds(Rejections& bad, std::initializer_list<WriterBindings*> bindings) {
  for (WriterBindings* b : bindings) {
    const std::uint64_t n = std::min(b->take_rebound(), bad.forged);
    bad.forged -= n;
    bad.before_rebind += n;
  }
}

}  // namespace

void WriterBindings::release(BodyKey key) {
  auto it = writer_of_.find(key);
  if (it == writer_of_.end()) return;
  key_of_.erase(it->second);
  writer_of_.erase(it);
}

std::optional<BodyKey> WriterBindings::key_of(WriterId writer) const {
  auto it = key_of_.find(writer);
  if (it == key_of_.end()) return std::nullopt;
  return it->second;
}

// --- bodies ----------------------------------------------------------------------------------

PortSpec body_port_spec(BodyKey self, const LinkConfig& config) {
  PortSpec spec;
  spec.vendor = config.vendor;
  spec.domain = config.domain;
  spec.name = body_name(self);
  spec.sense_readers = {self};
  spec.write_commands = true;
  spec.write_alive = true;
  spec.write_visits = spec.read_replies = !is_depot(self);
  spec.read_visits = spec.write_replies = is_depot(self);
  spec.write_depot_status = is_depot(self);
  spec.read_depot_status = !is_depot(self);
  spec.write_pose = config.pose_period_ticks > 0;
  spec.read_clock = true;
  spec.radio_self = self;
  spec.liveliness_lease = config.liveliness_lease;
  spec.repair_period = config.repair_period;
  spec.realtime = config.mode == Mode::kRealtime;
  spec.security = config.security;
  return spec;
}

DdsBodyLink::DdsBodyLink(BodyKey self, const LinkConfig& config, std::vector<BodyKey> radio_peers,
                         std::vector<BodyKey> status_peers)
    : self_(self),
      config_(config),
      radio_peers_(radio_peers.begin(), radio_peers.end()),
      status_peers_(status_peers.begin(), status_peers.end()) {
  port_ = make_port(body_port_spec(self, config));
  joined_ = Clock_::now();
}

DdsBodyLink::~DdsBodyLink() = default;

bool DdsBodyLink::heard_all_peers() const {
  return heard_radio_.size() >= radio_peers_.size() && heard_status_.size() >= status_peers_.size();
}

void DdsBodyLink::absorb(Arrivals& a) {
  absorb_clocks(a);
  absorb_senses(a);
  absorb_pheromones(a);
  absorb_status(a);
  settle_rebinds(stats_.rejected,
                 {&world_sense_, &world_clock_, &radio_senders_, &status_senders_});
  a.clear();
}

void DdsBodyLink::absorb_clocks(const Arrivals& a) {
  Rejections& bad = stats_.rejected;
  for (std::size_t k = 0; k < a.clocks.size(); ++k) {
    const Clock& c = a.clocks[k];
    if (invalid(c)) {
      ++bad.invalid;
    } else if (!world_clock_.accept(0, a.clock_from[k], false, false)) {
      ++bad.forged;
    } else {
      if (!heard_clock_) joined_running_ = c.phase == RunPhase::kRunning;
      heard_clock_ = true;
      phase_ = c.phase;
    }
  }
}

void DdsBodyLink::absorb_senses(Arrivals& a) {
  Rejections& bad = stats_.rejected;
  for (std::size_t k = 0; k < a.senses.size(); ++k) {
    Sense& s = a.senses[k];
    if (s.body != self_) {
      ++bad.unknown;
    } else if (invalid(s)) {
      ++bad.invalid;
    } else if (!world_sense_.accept(0, a.sense_from[k], false, false)) {
      ++bad.forged;
    } else if (s.tick == kHelloTick) {
      world_probed_ = answer_due_ = true;
    } else {
      ++stats_.senses;
      newest_tick_ = std::max(newest_tick_, s.tick);
      radio_positions_[s.tick] = s.radio_position;
      senses_[s.tick] = std::move(s);
    }
  }
}

// Radio: from a peer, sound, under its own writer, stamped neither before what was already
// delivered nor far beyond the newest Sense (a flood of such would otherwise pile up).
bool DdsBodyLink::radio_ok(BodyKey sender, bool peer, const char* why_invalid, std::uint32_t tick,
                           WriterBindings& bindings, WriterId writer) {
  const bool rebind = config_.mode == Mode::kRealtime;  // restarted peers rejoin only in real time
  const bool hello = tick == kHelloTick;
  Rejections& bad = stats_.rejected;
  if (!peer)
    ++bad.unknown;
  else if (why_invalid)
    ++bad.invalid;
  else if (!hello && (tick < consumed_below_ || (newest_tick_ > 0 && tick > newest_tick_ + 64)))
    ++bad.out_of_time;
  else if (!bindings.accept(sender, writer, hello, rebind))
    ++bad.forged;
  else
    return true;
  return false;
}

void DdsBodyLink::absorb_pheromones(Arrivals& a) {
  for (std::size_t k = 0; k < a.pheromones.size(); ++k) {
    Pheromone& p = a.pheromones[k];
    if (!radio_ok(p.sender, radio_peers_.count(p.sender) > 0, invalid(p), p.tick, radio_senders_,
                  a.pheromone_from[k]))
      continue;
    if (p.tick == kHelloTick) {
      heard_radio_.insert(p.sender);
      rehello_due_ = rehello_due_ || (p.kind == PheromoneKind::kVisit && p.request);
      continue;
    }
    if (p.to != self_ && p.to != kBroadcast) continue;  // the DDS filter should have dropped it
    ++stats_.pheromones;
    pheromones_[p.tick].push_back(std::move(p));
  }
}

void DdsBodyLink::absorb_status(const Arrivals& a) {
  for (std::size_t k = 0; k < a.depot_status.size(); ++k) {
    const DepotStatus& d = a.depot_status[k];
    if (!radio_ok(d.depot, status_peers_.count(d.depot) > 0, invalid(d), d.tick, status_senders_,
                  a.status_from[k]))
      continue;
    if (d.tick == kHelloTick) {
      heard_status_.insert(d.depot);
      continue;
    }
    ++stats_.depot_status;
    status_[d.tick].push_back(d);
  }
}

void DdsBodyLink::probe() {
  const auto now = Clock_::now();
  if (now >= token_due()) {
    Pose token;
    token.tick = newest_tick_;
    token.body = self_;
    port_->write_alive(token);  // the world takes me for dead once these stop
    last_assert_ = now;
  }
  if (phase_ != RunPhase::kHello) {
    late_hellos(now);
    return;
  }
  // Both directions with the world carry data, and every peer was heard: ready, at once, and
  // again at each later probe. The world probes only bodies it has not heard ready from, and in
  // real time a ready Command written before the world's reader matched is lost (volatile).
  const bool ready = world_probed_ && heard_all_peers();
  if (ready && !ready_sent_)
    spdlog::info(
        "discovery: ready {:.2f} s after joining (heard the world, {} radio peers, {} "
        "depot beacons)",
        std::chrono::duration<double>(now - joined_).count(), heard_radio_.size(),
        heard_status_.size());
  if (ready && answer_due_) send_ready();
  if (is_depot(self_) && config_.mode == Mode::kRealtime) rehello_status(now);
  if (now < last_probe_ + probe_interval_) return;
  last_probe_ = now;
  // Backing off: the radio topics are transient local, so a probe also reaches the readers that
  // match later, each with every earlier probe still in the history; repeats only cover losses.
  // At a fixed 1 s, 200 robots' 16 depots alone would send 6,400 a second (2 topics x 200 readers).
  probe_interval_ = std::clamp(2 * probe_interval_, config_.probe_period,
                               LinkConfig::kProbeBackoff * config_.probe_period);
  hello_radio();
  if (is_depot(self_)) hello_status();
  ++stats_.probes;
  if (probe_interval_ ==
      LinkConfig::kProbeBackoff * config_.probe_period)  // a slow discovery explains itself
    spdlog::info("discovery: heard {}/{} radio peers, {}/{} depot beacons, world {}",
                 heard_radio_.size(), radio_peers_.size(), heard_status_.size(),
                 status_peers_.size(), world_probed_ ? "yes" : "not yet");
}

// Hellos pass every filter and, in real time, bind the sender's writers wherever they arrive.
// Every depot sends ten once the run has started. A process that joined a running swarm (a
// restart) goes on saying hello every kLateHelloPeriods probe periods until the run ends: a
// reader that matches its new writers late (discovery under load, a peer that was stopped)
// binds them at the next one, not never (its old writers stay matched for a participant lease,
// up to 120 s).
void DdsBodyLink::late_hellos(std::chrono::steady_clock::time_point now) {
  const bool quick = is_depot(self_) && late_hellos_ < 10;
  if (!quick && !joined_running_) return;
  const auto period =
      quick ? config_.probe_period : LinkConfig::kLateHelloPeriods * config_.probe_period;
  if (now - last_probe_ < period) return;
  last_probe_ = now;
  ++late_hellos_;
  if (is_depot(self_)) hello_status();
  if (joined_running_) hello_radio();
}

// A hello on the radio topic this body writes: depots' replies to all robots, robots' visits to
// all depots.
void DdsBodyLink::hello_radio() {
  Pheromone hello;
  hello.tick = kHelloTick;
  hello.sender = self_;
  hello.to = is_depot(self_) ? kAllRobots : kAllDepots;
  hello.kind = is_depot(self_) ? PheromoneKind::kReply : PheromoneKind::kVisit;
  // A robot that has not heard every depot asks them to probe their status topic again.
  hello.request = !is_depot(self_) && heard_status_.size() < status_peers_.size();
  port_->write(hello);
}

void DdsBodyLink::hello_status() {
  DepotStatus st;
  st.tick = kHelloTick;
  st.depot = self_;
  port_->write(st);
  rehello_due_ = false;  // any status hello answers the robots' probes so far
}

// In real time DepotStatus is best effort and volatile: a status hello reaches only the readers
// matched when it is written. A robot that matched once the spacing had backed off waited up to
// 16 probe periods for the next (all 200 robots of a start, 16 s). So a depot says hello again
// when new readers of its writers matched, and when a probe came from a robot that has not heard
// every depot: matching is not symmetric, and a Fast DDS depot may match a Cyclone robot's reader
// a second before that reader matches the depot's writer, losing the first. At most once in
// kRehelloPeriods probe periods, since each costs a datagram per reader.
void DdsBodyLink::rehello_status(std::chrono::steady_clock::time_point now) {
  if (now >= last_match_check_ + rehello_spacing()) {
    last_match_check_ = now;
    const int matched = port_->status().matched_readers;
    rehello_due_ = rehello_due_ || matched > matched_seen_;
    matched_seen_ = matched;
  }
  if (rehello_due_ && now >= last_rehello_ + rehello_spacing()) {
    hello_status();
    last_rehello_ = now;
  }
}

std::chrono::microseconds DdsBodyLink::until_due(std::chrono::microseconds cap) const {
  auto due = std::min(token_due(), last_probe_ + probe_interval_);
  if (is_depot(self_) && config_.mode == Mode::kRealtime) {
    due = std::min(due, last_match_check_ + rehello_spacing());
    if (rehello_due_) due = std::min(due, last_rehello_ + rehello_spacing());
  }
  const auto left = std::chrono::duration_cast<std::chrono::microseconds>(due - Clock_::now());
  return std::clamp(left, std::chrono::microseconds(1000), cap);
}

void DdsBodyLink::send_ready() {
  Command ready;
  ready.tick = kHelloTick;
  ready.body = self_;
  port_->write(ready);
  ready_sent_ = true;
  answer_due_ = false;
}

void DdsBodyLink::poll() {
  port_->drain(scratch_);
  absorb(scratch_);
  probe();
}

void DdsBodyLink::wait(std::chrono::microseconds timeout) {
  port_->wait(timeout);
}

std::optional<std::uint32_t> DdsBodyLink::newest_sense() const {
  if (senses_.empty()) return std::nullopt;
  return senses_.rbegin()->first;
}

const Sense* DdsBodyLink::sense(std::uint32_t tick) {
  poll();
  auto it = senses_.find(tick);
  return it == senses_.end() ? nullptr : &it->second;
}

bool DdsBodyLink::inbox(const Sense& sense, Inbox& inbox) {
  poll();
  const double r = config_.communication_radius;
  if (config_.mode == Mode::kRealtime) {
    // No completeness in real time: whatever arrived stamped before this tick, tested against
    // where I am now.
    for (auto it = pheromones_.begin(); it != pheromones_.end() && it->first < sense.tick;) {
      for (auto& p : it->second)
        if (within_range(p.sender_position, sense.radio_position, r))
          inbox.pheromones.push_back(std::move(p));
      it = pheromones_.erase(it);
    }
    for (auto it = status_.begin(); it != status_.end() && it->first < sense.tick;) {
      for (auto& d : it->second)
        if (within_range(d.sender_position, sense.radio_position, r))
          inbox.depot_status.push_back(d);
      it = status_.erase(it);
    }
  } else if (sense.tick > 0) {
    // Lock-step: the manifest lists every sender within range at tick-1 and how many messages
    // it sent me; all of them must be here before I act.
    const std::uint32_t prev = sense.tick - 1;
    auto pos_it = radio_positions_.find(prev);
    if (pos_it == radio_positions_.end()) return false;  // cannot happen in lock-step
    const Vec2 me = pos_it->second;
    auto& ph = pheromones_[prev];
    auto& st = status_[prev];
    for (const auto& m : sense.manifest) {
      std::uint32_t have_p = 0, have_s = 0;
      for (const auto& p : ph)
        have_p += p.sender == m.sender && within_range(p.sender_position, me, r);
      for (const auto& d : st)
        have_s += d.depot == m.sender && within_range(d.sender_position, me, r);
      if (have_p < m.counts[0] || have_s < m.counts[1]) return false;
    }
    for (auto& p : ph)
      if (within_range(p.sender_position, me, r)) inbox.pheromones.push_back(std::move(p));
    for (auto& d : st)
      if (within_range(d.sender_position, me, r)) inbox.depot_status.push_back(d);
    pheromones_.erase(pheromones_.begin(), pheromones_.upper_bound(prev));
    status_.erase(status_.begin(), status_.upper_bound(prev));
  }
  sort_by_sender(inbox.pheromones);
  sort_by_sender(inbox.depot_status);
  senses_.erase(senses_.begin(), senses_.lower_bound(sense.tick));
  if (config_.mode == Mode::kLockstep) consumed_below_ = std::max(consumed_below_, sense.tick);
  radio_positions_.erase(radio_positions_.begin(),
                         radio_positions_.lower_bound(sense.tick > 0 ? sense.tick - 1 : 0));
  return true;
}

std::optional<FilterBox> next_filter_box(const LinkConfig& config,
                                         const std::optional<FilterBox>& current, const Vec2& at) {
  const double slack = config.filter_slack, half = config.communication_radius + slack;
  // A box on the arena's centre (the origin) that covers the arena is set once, there.
  if (config.arena_half_extent > 0 && half >= config.arena_half_extent) {
    if (current) return std::nullopt;
    return FilterBox{{0, 0}, half};
  }
  // Otherwise the box follows me, moved when I have gone half the slack from its centre.
  if (current && std::abs(at.x() - current->centre.x()) <= slack / 2 &&
      std::abs(at.y() - current->centre.y()) <= slack / 2)
    return std::nullopt;
  return FilterBox{at, half};
}

void DdsBodyLink::send(const Sense& sense, Outbox& out, Command& cmd) {
  const Vec2 at = sense.radio_position;
  if (auto box = next_filter_box(config_, filter_box_, at)) {
    filter_box_ = box;
    port_->set_filter(box->centre, box->half);
  }
  cmd.sends = count_sends(out.pheromones, out.depot_status);
  // In real time a late Command costs the tick and a late radio message nothing (receivers act
  // at the next tick): the Command goes before a fan-out to hundreds of readers.
  const bool command_first = config_.mode == Mode::kRealtime;
  if (command_first) port_->write(cmd);
  for (auto& p : out.pheromones) {
    p.tick = sense.tick;
    p.sender = self_;
    p.seq = seq_++;
    p.sender_position = at;
    port_->write(p);
  }
  stats_.pheromones_out += out.pheromones.size();
  stats_.depot_status_out += out.depot_status.size();
  for (auto& d : out.depot_status) {
    d.tick = sense.tick;
    d.depot = self_;
    d.seq = seq_++;
    d.sender_position = at;
    port_->write(d);
  }
  if (config_.pose_period_ticks > 0 && sense.tick % config_.pose_period_ticks == 0) {
    Pose pose{sense.tick, self_, at, sense.heading, cmd.activity, sense.carrying};
    port_->write(pose);
    ++stats_.poses_out;
  }
  if (!command_first) port_->write(cmd);  // lock-step: after the radio messages it counts
  ++stats_.commands;
}

// --- the world -------------------------------------------------------------------------------

PortSpec world_port_spec(const LinkConfig& config, const std::vector<BodyKey>& bodies) {
  PortSpec spec;
  spec.vendor = config.vendor;
  spec.domain = config.domain;
  spec.name = "world";
  spec.sense_writers = bodies;
  spec.read_commands = true;
  spec.read_alive = true;
  spec.write_clock = true;
  spec.read_pose = config.pose_period_ticks > 0;
  spec.liveliness_lease = config.liveliness_lease;
  spec.repair_period = config.repair_period;
  spec.realtime = config.mode == Mode::kRealtime;
  spec.security = config.security;
  return spec;
}

DdsWorldLink::DdsWorldLink(const LinkConfig& config, std::vector<BodyKey> bodies)
    : config_(config), bodies_(std::move(bodies)), known_(bodies_.begin(), bodies_.end()) {
  port_ = make_port(world_port_spec(config, bodies_));
}

DdsWorldLink::~DdsWorldLink() = default;

void DdsWorldLink::publish(const Sense& sense) {
  port_->write(sense);
  ++stats_.senses;
}

const Command* DdsWorldLink::command(BodyKey body, std::uint32_t tick) {
  auto it = latest_.find(body);
  return it != latest_.end() && it->second.tick == tick ? &it->second : nullptr;
}

const Command* DdsWorldLink::latest(BodyKey body) const {
  auto it = latest_.find(body);
  return it == latest_.end() ? nullptr : &it->second;
}

std::vector<BodyKey> DdsWorldLink::poll() {
  port_->drain(scratch_);
  const bool rebind = false;  // a restarted body is bound afresh only after release()
  Rejections& bad = stats_.rejected;
  for (std::size_t k = 0; k < scratch_.commands.size(); ++k) {
    Command& c = scratch_.commands[k];
    const bool hello = c.tick == kHelloTick;
    if (!known_.count(c.body)) {
      ++bad.unknown;
      continue;
    }
    if (invalid(c)) {
      ++bad.invalid;
      continue;
    }
    // A tick already applied, or beyond the next: no honest body sends one.
    if (!hello && (c.tick > tick_ + 2 || c.tick + 4096 < tick_)) {
      ++bad.out_of_time;
      continue;
    }
    if (!commanders_.accept(c.body, scratch_.command_from[k], hello, rebind)) {
      ++bad.forged;
      continue;
    }
    if (hello) {
      ready_.insert(c.body);
      continue;
    }
    ++stats_.commands;
    if (c.tick <= tick_ && c.tick + tick_started_.size() > tick_)
      command_delay_.add(std::chrono::duration<double, std::milli>(
                             Clock_::now() - tick_started_[c.tick % tick_started_.size()])
                             .count());
    for (const auto& s : c.sends) {
      stats_.pheromones += s.counts[0];
      stats_.depot_status += s.counts[1];
    }
    auto it = latest_.find(c.body);
    if (it == latest_.end() || it->second.tick <= c.tick) latest_[c.body] = std::move(c);
  }
  stats_.poses += scratch_.poses.size();
  // Liveliness tokens: the first writer to speak for a body is bound to it (again after a
  // release); a token under a bound body's id from another writer is forged.
  for (std::size_t k = 0; k < scratch_.alive.size(); ++k) {
    const BodyKey body = scratch_.alive[k].body;
    if (!known_.count(body))
      ++bad.unknown;
    else if (!alive_.accept(body, scratch_.alive_from[k], false, false))
      ++bad.forged;
    else
      ++tokens_[body];
  }
  settle_rebinds(bad, {&commanders_, &alive_});
  std::vector<BodyKey> lost;
  for (WriterId w : scratch_.alive_writers_lost)
    if (auto body = alive_.key_of(w)) lost.push_back(*body);  // a rogue's lapse kills nobody
  scratch_.clear();
  return lost;
}

void DdsWorldLink::wait(std::chrono::microseconds timeout) {
  port_->wait(timeout);
}

void DdsWorldLink::announce(const Clock& c) {
  port_->write(c);
}

bool DdsWorldLink::handshake(std::chrono::steady_clock::time_point deadline,
                             const std::atomic<bool>* stop) {
  auto last = Clock_::now() - config_.probe_period;
  while (ready_.size() < bodies_.size()) {
    if (Clock_::now() > deadline || (stop && stop->load())) return false;
    if (Clock_::now() - last >= config_.probe_period) {
      last = Clock_::now();
      announce({0, 0.0, RunPhase::kHello});
      for (BodyKey b : bodies_) {
        if (ready_.count(b)) continue;
        Sense probe;
        probe.tick = kHelloTick;
        probe.body = b;
        port_->write(probe);
        ++stats_.probes;
      }
    }
    poll();
    port_->wait(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace swarm::transport::dds
