# scout.ExplorationEnv: a Scout test as a Gymnasium environment (docs/python.md#explorationenv).
# Compiled into the scout module and run in its namespace; it subclasses gymnasium.Env when
# gymnasium is importable and otherwise offers the same reset/step API and space descriptions by
# duck typing.

import numpy as _np

try:
    import gymnasium as _gymnasium
    from gymnasium import spaces as _gym_spaces
except ImportError:
    _gymnasium = None
    _gym_spaces = None


class Box:
    """A box of float64 values in [low, high] (gymnasium.spaces.Box's fields)."""

    def __init__(self, low, high, shape):
        self.shape = tuple(shape)
        self.dtype = _np.dtype(_np.float64)
        self.low = _np.broadcast_to(_np.asarray(low, dtype=_np.float64), self.shape).copy()
        self.high = _np.broadcast_to(_np.asarray(high, dtype=_np.float64), self.shape).copy()

    def contains(self, x):
        """Whether x is an array of this shape within the bounds."""
        x = _np.asarray(x)
        return (x.shape == self.shape and _np.issubdtype(x.dtype, _np.number)
                and bool(_np.all(x >= self.low)) and bool(_np.all(x <= self.high)))

    def sample(self, rng=None):
        """A uniform sample (the bounds must be finite)."""
        rng = _np.random.default_rng() if rng is None else rng
        return rng.uniform(self.low, self.high)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, float64)"


class Discrete:
    """The integers 0 … n − 1 (gymnasium.spaces.Discrete's fields)."""

    def __init__(self, n):
        self.n = n
        self.shape = ()
        self.dtype = _np.dtype(_np.int64)

    def contains(self, x):
        """Whether x is an integer in range."""
        return isinstance(x, (int, _np.integer)) and not isinstance(x, bool) and 0 <= x < self.n

    def sample(self, rng=None):
        """A uniform sample."""
        rng = _np.random.default_rng() if rng is None else rng
        return int(rng.integers(self.n))

    def __repr__(self):
        return f"Discrete({self.n})"


class Dict:
    """Named sub-spaces (gymnasium.spaces.Dict's fields)."""

    def __init__(self, spaces):
        self.spaces = dict(spaces)

    def __getitem__(self, key):
        return self.spaces[key]

    def contains(self, x):
        """Whether x has exactly these keys, each in its space."""
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(s.contains(x[k]) for k, s in self.spaces.items()))

    def sample(self, rng=None):
        """A sample of each sub-space."""
        return {k: s.sample(rng) for k, s in self.spaces.items()}

    def __repr__(self):
        return f"Dict({self.spaces!r})"


def _box(low, high, shape):
    if _gym_spaces is not None:
        return _gym_spaces.Box(_np.broadcast_to(_np.asarray(low, _np.float64), shape).copy(),
                               _np.broadcast_to(_np.asarray(high, _np.float64), shape).copy(),
                               shape, _np.float64)
    return Box(low, high, shape)


def _discrete(n):
    return _gym_spaces.Discrete(n) if _gym_spaces is not None else Discrete(n)


def _dict(spaces):
    return _gym_spaces.Dict(spaces) if _gym_spaces is not None else Dict(spaces)


_Base = _gymnasium.Env if _gymnasium is not None else object

#: The discrete actions, by index: a whole step's worth of each command.
ACTIONS = ("forward", "backward", "left", "right")


class ExplorationEnv(_Base):
    """One Scout test per episode, the agent choosing each step's command.

    action="discrete": Discrete(4), ACTIONS[a] for a whole step. action="continuous": Box(-1, 1,
    (2,)) = (move, turn) as fractions of a step's maximum; the larger magnitude is executed
    (move on a tie), positive forward / left. Observation: {"scan": the last step's beams as rows
    (bearing °, range or -1 when nothing was measured, beacon 0/1), padded with (0, -1, 0) to
    `scan_beams` rows; "belief": (x, y, θ°, σx², σy²); with occupancy_patch=n also "occupancy":
    the n × n cells of the robot's occupancy map centred on the cell of the believed position,
    row 0 the lowest y, 0 unknown / 1 free / 2 occupied}. Reward: coverage gained this step (see
    _coverage). terminated: the robot was declared stuck; truncated: the runtime is over.

    Seeding follows Gymnasium: reset(seed=s) starts test 0 of base seed s; each later reset()
    without a seed starts the next test index, so one seed fixes the whole sequence of episodes.
    """

    metadata = {"render_modes": []}

    def __init__(self, config, action="discrete", *, seed=None, runtime=None, set=None,
                 scan_beams=1, occupancy_patch=None):
        from scout import Config, load_config
        self.config = config if isinstance(config, Config) else load_config(config)
        if action not in ("discrete", "continuous"):
            raise ValueError(f'action must be "discrete" or "continuous", got {action!r}')
        if not isinstance(scan_beams, int) or isinstance(scan_beams, bool) or scan_beams < 1:
            raise ValueError(f"scan_beams must be an integer ≥ 1, got {scan_beams!r}")
        if occupancy_patch is not None and (
                not isinstance(occupancy_patch, int) or isinstance(occupancy_patch, bool)
                or not 1 <= occupancy_patch <= 4096):
            raise ValueError(
                f"occupancy_patch must be None or an integer from 1 to 4096, got {occupancy_patch!r}")
        self.action_mode = action
        self.scan_beams = scan_beams
        self.occupancy_patch = occupancy_patch
        self._runtime = runtime
        self._set = set
        self._base_seed = self.config.seed if seed is None else seed
        self._test = 0
        self._next_test = 0
        self._sim = None
        self._coverage_before = 0.0
        if action == "discrete":
            self.action_space = _discrete(len(ACTIONS))
        else:
            self.action_space = _box(-1.0, 1.0, (2,))
        scan_low = _np.tile(_np.array([0.0, -1.0, 0.0]), (scan_beams, 1))
        scan_high = _np.tile(_np.array([360.0, _np.inf, 1.0]), (scan_beams, 1))
        spaces = {
            "scan": _box(scan_low, scan_high, (scan_beams, 3)),
            "belief": _box(_np.array([-_np.inf, -_np.inf, 0.0, 0.0, 0.0]), _np.inf, (5,)),
        }
        if occupancy_patch is not None:
            spaces["occupancy"] = _box(0, 2, (occupancy_patch, occupancy_patch))
        self.observation_space = _dict(spaces)
        # A Simulation now, so that a bad runtime or set is refused here rather than at reset().
        self._new_simulation(0)

    @property
    def simulation(self):
        """The episode's scout.Simulation (read it; stepping it directly bypasses the reward)."""
        return self._sim

    def _new_simulation(self, test):
        from scout import Simulation
        self._sim = Simulation(self.config, self._base_seed, test, runtime=self._runtime,
                               set=self._set, occupancy=self.occupancy_patch is not None)
        self._test = test
        self._coverage_before = self._coverage()

    def _coverage(self):
        """The coverage the reward is the gain of: the one place that defines it. The ground
        truth's coverage, observed / reachable cells (docs/truth.md)."""
        return self._sim.coverage

    def _observation(self):
        scan, belief = self._sim._observation(self.scan_beams)
        observation = {"scan": scan, "belief": belief}
        if self.occupancy_patch is not None:
            observation["occupancy"] = self._sim._occupancy_patch(self.occupancy_patch)
        return observation

    def _info(self):
        sim = self._sim
        return {"coverage": self._coverage_before, "time": sim.time, "collided": sim.collided}

    def reset(self, *, seed=None, options=None):
        """Starts an episode: (observation, info)."""
        if _gymnasium is not None:
            super().reset(seed=seed)
        if seed is not None:
            if isinstance(seed, bool) or not isinstance(seed, (int, _np.integer)) or seed < 0:
                raise ValueError(f"seed must be an integer ≥ 0, got {seed!r}")
            self._base_seed = int(seed)
            self._next_test = 0
        self._new_simulation(self._next_test)
        self._next_test += 1
        info = self._info()
        info.update(test=self._test, seed=self._sim.seed)
        return self._observation(), info

    def _command(self, action):
        if self.action_mode == "discrete":
            if type(action) is int and 0 <= action < len(ACTIONS):
                return ACTIONS[action]
            if isinstance(action, _np.ndarray) and action.shape == ():
                action = action.item()
            if (isinstance(action, bool) or not isinstance(action, (int, _np.integer))
                    or not 0 <= action < len(ACTIONS)):
                raise ValueError(
                    f"action must be an integer from 0 to {len(ACTIONS) - 1} "
                    f"({', '.join(ACTIONS)}), got {action!r}")
            return ACTIONS[int(action)]
        a = _np.asarray(action, dtype=_np.float64) if not isinstance(action, (str, bytes)) else None
        if a is None or a.shape != (2,) or not _np.all(_np.isfinite(a)) or _np.any(_np.abs(a) > 1.0):
            raise ValueError(
                f"action must be 2 finite numbers (move, turn) in [-1, 1], got {action!r}")
        move, turn = float(a[0]), float(a[1])
        if abs(turn) > abs(move):
            return ("left" if turn > 0 else "right", abs(turn) * self._sim.max_turn)
        if move == 0.0:
            return ("none", 0.0)
        return ("forward" if move > 0 else "backward", abs(move) * self._sim.max_move)

    def step(self, action):
        """One step: (observation, reward, terminated, truncated, info)."""
        sim = self._sim
        if sim.finished:
            raise RuntimeError("the episode is over: call reset()")
        sim.step(self._command(action))
        coverage = self._coverage()
        reward = coverage - self._coverage_before
        self._coverage_before = coverage
        terminated = sim.early_exit
        truncated = not terminated and sim.finished
        info = {"coverage": coverage, "time": sim.time, "collided": sim.collided}
        return self._observation(), reward, terminated, truncated, info

    def render(self):
        """Scout renders in its viewer (scout view); nothing here."""
        return None

    def close(self):
        """Releases the episode's simulation."""
        self._sim = None
