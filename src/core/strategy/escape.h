#pragma once

#include <initializer_list>

#include "core/random/rng.h"
#include "core/robot/robot.h"

namespace scout {

/// The escape rule of thesis 4.2: when a move is undone, the robot tries a direction it has not
/// yet tried for the current move. Records which command kinds were undone since the robot last
/// moved, and picks among the others.
class Escape {
 public:
  /// `kind` was tried and undone.
  void undone(CommandKind kind) { tried_ |= bit(kind); }
  /// The robot moved: a new move begins with nothing tried.
  void reset() { tried_ = 0; }
  bool tried(CommandKind kind) const { return (tried_ & bit(kind)) != 0; }

  /// One of `candidates` other than `forbidden` and not yet tried, uniformly at random; when
  /// every one was tried, the record starts over and any of them may be picked again.
  CommandKind pick(std::initializer_list<CommandKind> candidates, Rng& random,
                   CommandKind forbidden = CommandKind::none) {
    const auto allowed = [&](CommandKind k) { return k != forbidden && !tried(k); };
    int open = 0;
    for (CommandKind k : candidates) open += allowed(k);
    if (open == 0) {
      reset();
      for (CommandKind k : candidates) open += allowed(k);
    }
    int choice = static_cast<int>(random.uniform() * open);  // uniform() is in (0, 1]
    if (choice == open) --choice;
    for (CommandKind k : candidates) {
      if (!allowed(k)) continue;
      if (choice-- == 0) return k;
    }
    return CommandKind::none;  // every candidate is forbidden
  }

 private:
  static unsigned bit(CommandKind kind) { return 1u << static_cast<unsigned>(kind); }
  unsigned tried_ = 0;
};

}  // namespace scout
