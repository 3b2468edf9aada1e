"""random-walk (src/core/strategy/random_walk.cpp) ported to Python, decision for decision: the
same stream draws, the same arithmetic in radians, the same commands."""

import math

import scout


class RandomWalk:
    """Forward until a bump, then a uniform left turn in [minTurn, maxTurn]; a blocked turn backs
    off (then forward, right, back, …) and retries."""

    def __init__(self, params):
        self.min_turn = math.radians(params["minTurn"])
        self.max_turn = math.radians(params["maxTurn"])
        self.remaining = 0.0
        self.escape = None
        self.escaping = False
        self.last = ("none", 0.0)

    def decide(self, view):
        kind, amount = self.last
        if view.bumped:
            if self.escaping:
                self.escape = {"backward": "forward", "forward": "right"}.get(kind, "backward")
            elif kind == "forward":
                self.remaining = view.random.uniform(self.min_turn, self.max_turn)
            elif kind == "left":
                self.remaining += amount
                self.escape = "backward"
        self.escaping = self.escape is not None
        if self.escaping:
            if self.escape == "right":
                command = ("right", view.max_turn_radians)
            else:
                command = (self.escape, view.max_move)
            self.escape = None
        elif self.remaining > 0.0:
            a = min(self.remaining, view.max_turn_radians)
            self.remaining = 0.0 if a == self.remaining else self.remaining - a
            command = ("left", a)
        else:
            command = ("forward", view.max_move)
        self.last = command
        kind, amount = command
        return scout.Command(kind, amount, radians=True)


def register(name="py-random-walk"):
    scout.register_strategy(name, RandomWalk,
                            params={"minTurn": (90.0, 0.0, 360.0), "maxTurn": (270.0, 0.0, 360.0)})
    return name
