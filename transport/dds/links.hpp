// The Bus over DDS: BodyLink and WorldLink built on a vendor Port, with discovery proven by
// data and each tick's radio messages proven complete against the world's manifest.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "core/histogram.hpp"
#include "transport/bus.hpp"
#include "transport/dds/port.hpp"

namespace swarm::transport::dds {

using transport::Mode;
const char* mode_name(Mode m);

struct LinkConfig {
  Vendor vendor = Vendor::kCyclone;
  int domain = 0;
  Mode mode = Mode::kLockstep;
  double communication_radius = 2.0;
  // The DDS filter box is the radius plus this slack; it moves when its owner has moved half
  // the slack, so the box always contains the exact disc of any tick in flight. Each move
  // re-announces the reader to every participant (Fast DDS: its filter parameters travel by
  // discovery), so it is wide: with 1 m, those announcements were a fifth of all datagrams.
  double filter_slack = 4.0;
  // Half the arena's longer side (0: unknown). When the box centred on the arena's centre
  // covers the arena, it is set there once and never moves: a move would re-announce the
  // reader to filter out senders beyond the radius, which the exact test drops anyway.
  double arena_half_extent = 0;
  std::chrono::milliseconds repair_period{100};  // PortSpec::repair_period
  std::uint32_t pose_period_ticks = 32;          // Pose telemetry, 0: never
  std::chrono::milliseconds liveliness_lease{2000};
  std::chrono::milliseconds probe_period{200};  // discovery probes while not all peers are heard
  static constexpr int kProbeBackoff = 16;      // their spacing doubles up to this many periods
  static constexpr int kRehelloPeriods = 4;     // real time: a depot's status probe for new readers
  static constexpr int kLateHelloPeriods =
      25;  // a body that joined a running swarm: hellos this far apart
  std::optional<SecurityFiles> security;  // DDS Security on (PortSpec::security)
};

// The endpoints of a body's participant and of the world's: what the links create, and what the
// launcher's permissions documents grant.
PortSpec body_port_spec(BodyKey self, const LinkConfig& config);
PortSpec world_port_spec(const LinkConfig& config, const std::vector<BodyKey>& bodies);

// The DDS filter box of a receiver at `at` whose box is now `current` (none before the first
// tick): the box to set, or nothing when the current one still contains the exact disc of every
// tick in flight.
struct FilterBox {
  Vec2 centre;
  double half = 0;
};
std::optional<FilterBox> next_filter_box(const LinkConfig& config,
                                         const std::optional<FilterBox>& current, const Vec2& at);

// What a link refused to use, by reason (docs/faults.md: bad input).
struct Rejections {
  std::uint64_t forged = 0;       // an id bound to another DDS writer
  std::uint64_t invalid = 0;      // not finite, out of range, too long
  std::uint64_t unknown = 0;      // an id that is not one of this link's peers
  std::uint64_t out_of_time = 0;  // a tick already consumed, or far in the future
  // Refused under a bound id from a new writer that then said hello: a restarted body's samples
  // that arrived before its hello, not forgeries (moved out of `forged` when the hello comes).
  std::uint64_t before_rebind = 0;
  std::uint64_t total() const { return forged + invalid + unknown + out_of_time + before_rebind; }
  bool operator==(const Rejections&) const = default;
  Rejections& operator+=(const Rejections& o) {
    forged += o.forged;
    invalid += o.invalid;
    unknown += o.unknown;
    out_of_time += o.out_of_time;
    before_rebind += o.before_rebind;
    return *this;
  }
};

// The world: Senses and probes it sent, the rest it accepted. A body: Commands and probes it
// sent, Senses and radio messages it accepted, and what it published on the radio (`*_out`).
struct LinkStats {
  std::uint64_t senses = 0, commands = 0, pheromones = 0, depot_status = 0, poses = 0;
  std::uint64_t probes = 0;
  std::uint64_t pheromones_out = 0, depot_status_out = 0, poses_out = 0;
  Rejections rejected;
};

// Binds each sender id to the first DDS writer heard using it; later samples under that id from
// any other writer are forgeries. A restarted process has a new writer: it is bound afresh after
// release() (the world, once the old one's liveliness lapsed), or by its discovery hello when
// `rebind_on_hello` (real time). Without DDS Security, a participant that forges the very first
// hello of an id still wins it.
class WriterBindings {
 public:
  bool accept(BodyKey key, WriterId writer, bool hello, bool rebind_on_hello);
  void release(BodyKey key);
  std::optional<BodyKey> key_of(WriterId writer) const;
  // Samples refused from writers that later rebound their id by hello, since the last call:
  // the caller moves them from `forged` to `before_rebind`.
  std::uint64_t take_rebound();

 private:
  std::map<BodyKey, WriterId> writer_of_;
  std::map<WriterId, BodyKey> key_of_;
  // Refusals per (id, writer) not bound to it, until that writer rebinds; bounded, so that a
  // participant inventing writers cannot grow it (the excess stays counted as forged).
  static constexpr std::size_t kMaxPending = 256;
  std::map<std::pair<BodyKey, WriterId>, std::uint64_t> refused_;
  std::uint64_t rebound_ = 0;
};

// A robot's or depot's link. Discovery: it probes the radio topics and answers the world's
// Sense probe once it has heard a probe from every peer it must exchange radio messages with.
class DdsBodyLink final : public BodyLink {
 public:
  // `radio_peers`: bodies whose radio messages this body must be able to receive (robots:
  // every depot; depots: every robot). `status_peers`: depots whose DepotStatus it receives.
  DdsBodyLink(BodyKey self, const LinkConfig& config, std::vector<BodyKey> radio_peers,
              std::vector<BodyKey> status_peers);
  ~DdsBodyLink() override;

  BodyKey key() const override { return self_; }
  const Sense* sense(std::uint32_t tick) override;
  bool inbox(const Sense& sense, Inbox& inbox) override;
  void send(const Sense& sense, Outbox& out, Command& cmd) override;

  // Pumps discovery (probes, answers) and stores whatever arrived; call while waiting.
  void poll();
  // Blocks up to `timeout` for data.
  void wait(std::chrono::microseconds timeout);
  // React on the DDS thread instead (see Port::set_data_callback).
  void on_data(std::function<void()> callback) { port_->set_data_callback(std::move(callback)); }
  // The world's phase as last heard, and the newest Sense tick held (real-time mode).
  RunPhase phase() const { return phase_; }
  // How often the main thread must poll so that a liveliness token goes out every quarter lease.
  std::chrono::milliseconds token_period() const { return config_.liveliness_lease / 4; }
  // While discovering, how long the pump may sleep: until poll() next has something to send
  // unasked (a token, a probe, a depot's status probe), within [1 ms, cap]. Data that needs an
  // answer runs poll() on arrival.
  std::chrono::microseconds until_due(std::chrono::microseconds cap) const;
  std::optional<std::uint32_t> newest_sense() const;
  bool heard_all_peers() const;
  const LinkStats& stats() const { return stats_; }

 private:
  void absorb(Arrivals& a);  // what arrived, checked, into the per-tick stores
  void absorb_clocks(const Arrivals& a);
  void absorb_senses(Arrivals& a);
  void absorb_pheromones(Arrivals& a);
  void absorb_status(const Arrivals& a);
  bool radio_ok(BodyKey sender, bool peer, const char* why_invalid, std::uint32_t tick,
                WriterBindings& bindings, WriterId writer);
  void probe();
  // Due a little before token_period(), at which a waiting body is polled, so that each such
  // poll sends one (due at exactly the period, a poll a little early skipped it: one every half
  // lease).
  std::chrono::steady_clock::time_point token_due() const {
    return last_assert_ + token_period() * 4 / 5;
  }
  std::chrono::milliseconds rehello_spacing() const {
    return LinkConfig::kRehelloPeriods * config_.probe_period;
  }
  void send_ready();
  void late_hellos(std::chrono::steady_clock::time_point now);
  void hello_radio();
  void hello_status();                                             // depots
  void rehello_status(std::chrono::steady_clock::time_point now);  // depots, real time

  BodyKey self_;
  LinkConfig config_;
  std::unique_ptr<Port> port_;
  std::set<BodyKey> radio_peers_, status_peers_;
  std::set<BodyKey> heard_radio_, heard_status_;
  bool world_probed_ = false;
  bool answer_due_ = false;  // a world probe arrived since the last ready Command
  RunPhase phase_ = RunPhase::kHello;
  std::chrono::steady_clock::time_point last_probe_{};
  std::chrono::milliseconds probe_interval_{0};  // the discovery probes' current spacing
  std::chrono::steady_clock::time_point last_match_check_{}, last_rehello_{};
  int matched_seen_ = 0;      // readers matched to my writers at the last check
  bool rehello_due_ = false;  // new readers matched, or a robot asked
  bool ready_sent_ = false;
  std::chrono::steady_clock::time_point joined_;  // the participant was created
  std::chrono::steady_clock::time_point last_assert_{};
  int late_hellos_ = 0;
  bool joined_running_ = false;  // the first clock it heard was a running one: a restarted process
  bool heard_clock_ = false;
  // The world's writers (Sense, Clock) and the radio senders', as bound.
  WriterBindings world_sense_, world_clock_, radio_senders_, status_senders_;
  std::uint32_t newest_tick_ = 0;     // the newest Sense tick held
  std::uint32_t consumed_below_ = 0;  // radio messages stamped earlier were already delivered

  std::map<std::uint32_t, Sense> senses_;                       // by tick
  std::map<std::uint32_t, Vec2> radio_positions_;               // mine, by tick
  std::map<std::uint32_t, std::vector<Pheromone>> pheromones_;  // by stamped tick
  std::map<std::uint32_t, std::vector<DepotStatus>> status_;    // by stamped tick
  std::optional<FilterBox> filter_box_;
  std::uint32_t seq_ = 0;
  Arrivals scratch_;
  LinkStats stats_;
};

// The world's link. Discovery: it probes every body's Sense topic until that body answers
// with a probe Command, which proves both directions carry data.
class DdsWorldLink final : public ServerLink {
 public:
  DdsWorldLink(const LinkConfig& config, std::vector<BodyKey> bodies);
  ~DdsWorldLink() override;

  void publish(const Sense& sense) override;
  const Command* command(BodyKey body, std::uint32_t tick) override;

  // Discovery by data; false if `deadline` passes or `*stop` is set first (ready() says who
  // answered).
  bool handshake(std::chrono::steady_clock::time_point deadline,
                 const std::atomic<bool>* stop = nullptr);
  const std::set<BodyKey>& ready() const { return ready_; }
  void announce(const Clock& c);
  // Stores what arrived; returns bodies whose liveliness lapsed since the last call.
  std::vector<BodyKey> poll() override;
  void wait(std::chrono::microseconds timeout);
  void on_data(std::function<void()> callback) override {
    port_->set_data_callback(std::move(callback));
  }
  // The newest command of `body`, whatever its tick (real-time mode).
  const Command* latest(BodyKey body) const override;
  // The tick the world is at: Commands stamped far from it are refused.
  void set_tick(std::uint32_t tick) override {
    tick_ = tick;
    tick_started_[tick % tick_started_.size()] = std::chrono::steady_clock::now();
  }
  // How long after set_tick(t) each Command(t) reached poll() (late ones included).
  const DurationHistogram& command_delay() const { return command_delay_; }
  // `body` is dead: the next writer to command, or to send a liveliness token, under its id
  // (its restarted or continued process) is bound.
  void release(BodyKey body) override {
    commanders_.release(body);
    alive_.release(body);
  }
  // Liveliness tokens accepted from `body` so far: one more after a lapse means it is alive.
  std::uint64_t tokens(BodyKey body) const override {
    auto it = tokens_.find(body);
    return it == tokens_.end() ? 0 : it->second;
  }
  const LinkStats& stats() const { return stats_; }
  PortStatus port_status() { return port_->status(); }

 private:
  LinkConfig config_;
  std::vector<BodyKey> bodies_;
  std::unique_ptr<Port> port_;
  std::set<BodyKey> ready_;
  std::map<BodyKey, Command> latest_;
  std::set<BodyKey> known_;
  WriterBindings commanders_, alive_;  // Command and liveliness-token writers, as bound
  std::map<BodyKey, std::uint64_t> tokens_;
  std::uint32_t tick_ = 0;
  std::array<std::chrono::steady_clock::time_point, 64> tick_started_{};  // by tick % 64
  DurationHistogram command_delay_;
  Arrivals scratch_;
  LinkStats stats_;
};

}  // namespace swarm::transport::dds
