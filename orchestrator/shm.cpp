// /dev/shm ownership from /proc: file descriptors and memory maps of the swarm's processes.
#include "orchestrator/shm.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string_view>

namespace swarm::orchestrator::shm {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kDir = "/dev/shm/";

// The entry name of a /dev/shm path, or "" (also for files in subfolders, which are not entries).
std::string entry_of(std::string_view path) {
  if (path.substr(0, kDir.size()) != kDir) return "";
  path.remove_prefix(kDir.size());
  constexpr std::string_view kDeleted = " (deleted)";
  if (path.size() > kDeleted.size() && path.substr(path.size() - kDeleted.size()) == kDeleted)
    return "";
  if (path.empty() || path.find('/') != std::string_view::npos) return "";
  return std::string(path);
}

}  // namespace

std::set<std::string> entries() {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(kDir, ec)) out.insert(e.path().filename().string());
  return out;
}

std::set<std::string> held_by(pid_t pid) {
  std::set<std::string> out;
  const fs::path proc = "/proc/" + std::to_string(pid);
  std::error_code ec;
  for (const auto& fd : fs::directory_iterator(proc / "fd", ec)) {
    std::error_code link_ec;
    const std::string target = fs::read_symlink(fd.path(), link_ec).string();
    if (const std::string e = entry_of(target); !link_ec && !e.empty()) out.insert(e);
  }
  // A mapping's path is its last field, after address, perms, offset, dev and inode.
  std::ifstream maps(proc / "maps");
  for (std::string line; std::getline(maps, line);) {
    const auto at = line.find(kDir);
    if (at == std::string::npos) continue;
    if (const std::string e = entry_of(std::string_view(line).substr(at)); !e.empty())
      out.insert(e);
  }
  return out;
}

bool held_outside(const std::string& name, pid_t group) {
  std::error_code ec;
  for (const auto& p : fs::directory_iterator("/proc", ec)) {
    const std::string s = p.path().filename().string();
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(s));
    if (group > 0 && getpgid(pid) == group) continue;
    if (held_by(pid).count(name)) return true;
  }
  return false;
}

Ledger::Ledger() : before_(entries()) {}

void Ledger::observe(pid_t pid) {
  for (auto& e : held_by(pid))
    if (!before_.count(e)) seen_.insert(e);
}

Ledger::Cleanup Ledger::clean(pid_t group) const {
  Cleanup c;
  for (const auto& e : entries()) {
    if (before_.count(e)) continue;
    if (seen_.count(e) && !held_outside(e, group)) {
      std::error_code ec;
      fs::remove(fs::path(kDir) / e, ec);
      c.removed.push_back(e);
    } else {
      c.left_alone.push_back(e);
    }
  }
  return c;
}

}  // namespace swarm::orchestrator::shm
