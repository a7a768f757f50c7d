// The Bus: how bodies and the world exchange the tick protocol's messages, whatever carries them.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/messages.hpp"

namespace swarm::transport {

// Lock-step: the world waits for every live body's Command each tick (deterministic). Real time:
// it steps on the wall clock with each body's newest Command.
enum class Mode { kLockstep, kRealtime };

// A body's (robot's or depot's) connection to the swarm.
class BodyLink {
 public:
  virtual ~BodyLink() = default;
  virtual BodyKey key() const = 0;
  // The Sense of `tick` addressed to this body, or nullptr until it has arrived.
  virtual const Sense* sense(std::uint32_t tick) = 0;
  // Fills `inbox` with every counted radio message stamped sense.tick - 1 that is addressed to
  // this body (or broadcast) and passed its range filter, in (sender, seq) order. Returns false
  // while the set is incomplete: the body must not act on part of its inputs.
  virtual bool inbox(const Sense& sense, Inbox& inbox) = 0;
  // Stamps and publishes this tick's radio messages, then the command (with their counts);
  // `out` and `cmd` may be left moved-from.
  virtual void send(const Sense& sense, Outbox& out, Command& cmd) = 0;
};

// The world's connection to the swarm.
class WorldLink {
 public:
  virtual ~WorldLink() = default;
  virtual void publish(const Sense& sense) = 0;
  // The command `body` sent for `tick`, or nullptr if it has not (yet) arrived.
  virtual const Command* command(BodyKey body, std::uint32_t tick) = 0;
};

// What the world server's loop (world/server.hpp) needs beyond WorldLink: who is alive, and in
// real time each body's newest Command.
class ServerLink : public WorldLink {
 public:
  // The tick the world is at: a link may refuse Commands stamped far from it.
  virtual void set_tick(std::uint32_t tick) = 0;
  // Stores what arrived; returns the bodies whose liveliness lapsed since the last call.
  virtual std::vector<BodyKey> poll() = 0;
  // The newest command of `body`, whatever its tick (real-time mode), or nullptr.
  virtual const Command* latest(BodyKey body) const = 0;
  // `body` is dead: the next process to speak under its id (restarted, continued) is bound.
  virtual void release(BodyKey body) = 0;
  // Liveliness tokens heard from `body` so far: one more after a lapse means it is alive.
  virtual std::uint64_t tokens(BodyKey body) const = 0;
  // `callback` runs on the link's receive thread whenever data arrives (nullptr: no more).
  virtual void on_data(std::function<void()> callback) = 0;
};

// One tick of a body: wait for its Sense and complete inbox, run its logic, publish.
// Logic is any type with `Command step(const Sense&, const Inbox&, Outbox&)`.
// Returns false (and does nothing) while the tick's inputs are not all there.
template <class Logic>
bool step_body(BodyLink& link, Logic& logic, std::uint32_t tick, Inbox& inbox, Outbox& out) {
  const Sense* s = link.sense(tick);
  if (s == nullptr) return false;
  inbox.clear();
  if (!link.inbox(*s, inbox)) return false;
  out.clear();
  Command cmd = logic.step(*s, inbox, out);
  cmd.tick = tick;
  cmd.body = link.key();
  link.send(*s, out, cmd);
  return true;
}

}  // namespace swarm::transport
