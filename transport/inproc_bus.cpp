// In-process Bus: mailboxes per body, radio delivery at the end of each tick.
#include "transport/inproc_bus.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace swarm::transport {

struct InprocBus::Slot {
  BodyKey key = 0;
  // What end_tick's range checks need of the body's Sense, kept beside the rest of the hot state.
  bool has_sense = false;
  std::uint32_t sense_tick = 0;
  Vec2 radio_position{0, 0};
  const Sense* lent = nullptr;  // lend(): the caller's Sense, read in place until the body sends
  Command command;
  bool has_command = false;
  Inbox delivered;  // stamped sense_tick - 1
  std::uint32_t seq = 0;
  std::unique_ptr<Sense> copy;  // publish(): allocated on first use, apart from the hot state
};

// A body's link is its slot: one contiguous array of them, visited in key order every tick.
class InprocBus::Body final : public BodyLink {
 public:
  Body(InprocBus& bus, BodyKey key) : bus_(&bus) { slot_.key = key; }
  Slot& slot() { return slot_; }
  BodyKey key() const override { return slot_.key; }
  const Sense* sense(std::uint32_t tick) override {
    if (!slot_.has_sense || slot_.sense_tick != tick) return nullptr;
    // A lent buffer may since hold another body's Sense (a dead body does not send).
    if (slot_.lent)
      return slot_.lent->body == slot_.key && slot_.lent->tick == tick ? slot_.lent : nullptr;
    return slot_.copy.get();
  }
  bool inbox(const Sense&, Inbox& inbox) override {
    std::swap(inbox, slot_.delivered);
    slot_.delivered.clear();
    return true;
  }
  void send(const Sense& sense, Outbox& out, Command& cmd) override {
    cmd.sends = count_sends(out.pheromones, out.depot_status);
    for (auto& p : out.pheromones) {
      p.tick = sense.tick;
      p.sender = slot_.key;
      p.seq = slot_.seq++;
      p.sender_position = sense.radio_position;
      bus_->pending_pheromones_.push_back(std::move(p));
    }
    for (auto& d : out.depot_status) {
      d.tick = sense.tick;
      d.depot = slot_.key;
      d.seq = slot_.seq++;
      d.sender_position = sense.radio_position;
      bus_->pending_status_.push_back(d);
    }
    bus_->stats_.pheromones += out.pheromones.size();
    bus_->stats_.depot_status += out.depot_status.size();
    ++bus_->stats_.commands;
    slot_.command = std::move(cmd);
    slot_.has_command = true;
    slot_.lent = nullptr;
  }

 private:
  InprocBus* bus_;
  Slot slot_;
};

// Delivery is synchronous, so the server finds every Command when it looks: nothing lapses, and
// there is no receive thread to wake it.
class InprocBus::World final : public ServerLink {
 public:
  explicit World(InprocBus& bus) : bus_(bus) {}
  void publish(const Sense& sense) override {
    Slot& s = bus_.slot(sense.body);
    if (!s.copy) s.copy = std::make_unique<Sense>();
    *s.copy = sense;
    s.lent = nullptr;
    bus_.note_sense(s, sense);
  }
  const Command* command(BodyKey body, std::uint32_t tick) override {
    Slot& s = bus_.slot(body);
    return s.has_command && s.command.tick == tick ? &s.command : nullptr;
  }
  void set_tick(std::uint32_t) override {}
  std::vector<BodyKey> poll() override { return {}; }
  const Command* latest(BodyKey body) const override {
    const Slot& s = bus_.slot(body);
    return s.has_command ? &s.command : nullptr;
  }
  void release(BodyKey) override {}
  std::uint64_t tokens(BodyKey) const override { return 0; }
  void on_data(std::function<void()>) override {}

 private:
  InprocBus& bus_;
};

InprocBus::InprocBus(std::vector<BodyKey> bodies, double communication_radius, const Rect& area)
    : radius_(communication_radius), receivers_(area, communication_radius) {
  if (!std::is_sorted(bodies.begin(), bodies.end()))
    throw std::invalid_argument("InprocBus: bodies must be in key order");
  bodies_.reserve(bodies.size());
  for (BodyKey k : bodies) {
    if (!is_depot(k)) ++robots_;
    bodies_.emplace_back(*this, k);
  }
  world_link_ = std::make_unique<World>(*this);
}

InprocBus::~InprocBus() = default;

void InprocBus::note_sense(Slot& s, const Sense& sense) {
  s.has_sense = true;
  s.sense_tick = sense.tick;
  s.radio_position = sense.radio_position;
  ++stats_.senses;
}

void InprocBus::lend(const Sense& sense) {
  Slot& s = slot(sense.body);
  s.lent = &sense;
  note_sense(s, sense);
}

InprocBus::Body& InprocBus::at(BodyKey key) {
  // Keys are dense per kind (robots 0.., depots kDepotKeyBase..): index them directly.
  const std::size_t i = is_depot(key) ? robots_ + (key - kDepotKeyBase) : key;
  if (i >= bodies_.size() || bodies_[i].key() != key)
    throw std::out_of_range("InprocBus: unknown body " + body_name(key));
  return bodies_[i];
}

InprocBus::Slot& InprocBus::slot(BodyKey key) {
  return at(key).slot();
}

BodyLink& InprocBus::body(BodyKey key) {
  return at(key);
}

ServerLink& InprocBus::world() {
  return *world_link_;
}

void InprocBus::end_tick(std::uint32_t tick) {
  // Addressed messages reach one receiver; broadcasts every body in range. Senders ran in key
  // order, so each receiver's list is already in (sender, seq) order.
  auto in_range = [this](const Slot& receiver, const Vec2& from) {
    return receiver.has_sense && within_range(receiver.radio_position, from, radius_);
  };
  for (auto& p : pending_pheromones_) {
    if (p.tick != tick) continue;
    if (p.to != kBroadcast) {
      Slot& r = slot(p.to);
      if (receives(r.key, Topic::kPheromone) && in_range(r, p.sender_position)) {
        r.delivered.pheromones.push_back(std::move(p));
        ++stats_.radio_deliveries;
      } else {
        ++stats_.radio_out_of_range;
      }
      continue;
    }
    for (auto& b : bodies_) {
      Slot& r = b.slot();
      if (r.key == p.sender || !receives(r.key, Topic::kPheromone)) continue;
      if (in_range(r, p.sender_position)) {
        r.delivered.pheromones.push_back(p);
        ++stats_.radio_deliveries;
      }
    }
  }
  if (!pending_status_.empty()) {
    // Only robots receive DepotStatus: index them by position once, then visit only those near
    // each sender (the exact test below decides).
    receiver_positions_.resize(robots_);
    for (std::size_t i = 0; i < robots_; ++i)
      receiver_positions_[i] = bodies_[i].slot().radio_position;
    receivers_.rebuild(receiver_positions_);
    for (const auto& d : pending_status_) {
      if (d.tick != tick) continue;
      receivers_.for_each_near(d.sender_position, radius_, [&](std::uint32_t i) {
        Slot& r = bodies_[i].slot();
        if (in_range(r, d.sender_position)) {
          r.delivered.depot_status.push_back(d);
          ++stats_.radio_deliveries;
        }
      });
    }
  }
  pending_pheromones_.clear();
  pending_status_.clear();
}

}  // namespace swarm::transport
