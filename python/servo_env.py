"""pmvs.gym: ServoEnv, a training environment over pmvs.Session (docs/python.md, "Training").

When gymnasium is importable, ServoEnv subclasses gymnasium.Env and its spaces are
gymnasium.spaces.Box and Dict; otherwise it has the same attributes and methods, with the Box and
Dict below (the same constructor, shape, dtype, low, high, sample, contains, seed). This file is
compiled into the module (python/CMakeLists.txt) and run as the submodule pmvs.gym, where _pmvs is
the module itself.
"""
import numpy as np

try:
    import gymnasium as _gymnasium
    from gymnasium import spaces as _spaces

    Env = _gymnasium.Env
    Box = _spaces.Box
    Dict = _spaces.Dict
    HAVE_GYMNASIUM = True
except ImportError:
    HAVE_GYMNASIUM = False

    class Env:
        """gymnasium.Env's attributes, without gymnasium."""
        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        action_space = None
        observation_space = None

        @property
        def unwrapped(self):
            return self

        def close(self):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *args):
            self.close()
            return False

    class Box:
        """A box of R^n (gymnasium.spaces.Box's constructor and checks): low <= x <= high,
        elementwise, of the given shape and dtype."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.dtype = np.dtype(dtype)
            if shape is None:
                shape = np.shape(low) if np.ndim(low) else np.shape(high)
            self.shape = tuple(int(n) for n in shape)
            self.low = np.broadcast_to(np.asarray(low, self.dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, self.dtype), self.shape).copy()
            self._rng = np.random.default_rng(seed)

        def seed(self, seed=None):
            self._rng = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            if self.dtype.kind in "ui":
                return self._rng.integers(self.low, self.high, endpoint=True, dtype=self.dtype)
            lo, hi = self.low.astype(np.float64), self.high.astype(np.float64)
            x = self._rng.standard_normal(self.shape)
            bounded = np.isfinite(lo) & np.isfinite(hi)
            x = np.where(bounded, lo + (hi - lo) * self._rng.random(self.shape), x)
            x = np.where(np.isfinite(lo) & ~np.isfinite(hi), lo + self._rng.exponential(size=self.shape), x)
            x = np.where(~np.isfinite(lo) & np.isfinite(hi), hi - self._rng.exponential(size=self.shape), x)
            return x.astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return bool(x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                        and np.all(x >= self.low) and np.all(x <= self.high))

        __contains__ = contains

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    class Dict:
        """A dict of spaces (gymnasium.spaces.Dict): contains() checks every key."""

        def __init__(self, spaces, seed=None):
            self.spaces = dict(spaces)
            if seed is not None:
                self.seed(seed)

        def seed(self, seed=None):
            seeds = np.random.SeedSequence(seed).generate_state(len(self.spaces))
            for s, k in zip(seeds, self.spaces.values()):
                k.seed(int(s))
            return [seed]

        def sample(self):
            return {k: s.sample() for k, s in self.spaces.items()}

        def contains(self, x):
            return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                    and all(self.spaces[k].contains(v) for k, v in x.items()))

        __contains__ = contains

        def __getitem__(self, key):
            return self.spaces[key]

        def keys(self):
            return self.spaces.keys()

        def __repr__(self):
            return "Dict(" + ", ".join(f"{k!r}: {s}" for k, s in self.spaces.items()) + ")"


# The stop rules of an episode (docs/stop_rules.md), as --set overrides of the scenario.
# "default": pmvs run's. "terminal": only the states that end an episode terminate it (the law's
# own statuses such as target_lost and non_finite, border with border.policy stop, plane_crossed,
# converged, joint_limit, interrupted); the rules that judge a run's progress (settled,
# settled_off_goal, stalled, diverged) are off, so an agent at rest runs to servo.max_iterations
# and is truncated there.
STOP_RULES = {
    "default": [],
    "terminal": ["servo.stop.settle_frames=0", "servo.stop.no_progress_frames=0",
                 "servo.stop.chatter_jumps=0", "servo.stop.growth_frames=0",
                 "servo.stop.growth_factor=0"],
}


def twist_limits(robot):
    """The action box's half-widths (m/s x 3, rad/s x 3) from a scenario's robot block: the free
    camera's and ray-cast plant's robot.max_linear_speed and max_angular_speed where set (> 0),
    else robot.joint_velocity_limit's smallest prismatic (first three) and revolute (last three)
    limits, the gantry's joint speeds."""
    jvl = robot["joint_velocity_limit"]
    lin = robot["max_linear_speed"] if robot["max_linear_speed"] > 0 else min(jvl[:3])
    ang = robot["max_angular_speed"] if robot["max_angular_speed"] > 0 else min(jvl[3:])
    return np.array([lin] * 3 + [ang] * 3, dtype=np.float64)


class ServoEnv(Env):
    """A servo run as a training environment: the camera twist is the action, the camera image
    (and the scenario's law's features) the observation, a scale-free pose reward
    (docs/python.md, "Training").

    ServoEnv(scenario=None, set=[], stop_rules="terminal", image_dtype="uint8",
             initial_sampler=None, out=None, render_mode=None, depth=False)
    """
    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, scenario=None, set=[], stop_rules="terminal", image_dtype="uint8",
                 initial_sampler=None, out=None, render_mode=None, depth=False):
        if not isinstance(set, (list, tuple)):
            raise TypeError('set: must be a list of "key.path=value" strings, got '
                            + type(set).__name__)
        if stop_rules not in STOP_RULES:
            raise ValueError(f"stop_rules: must be one of {', '.join(STOP_RULES)}, got {stop_rules!r}")
        if image_dtype not in ("uint8", "float32"):
            raise ValueError(f"image_dtype: must be uint8 or float32, got {image_dtype!r}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: must be None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        self.stop_rules = stop_rules
        if not isinstance(depth, bool):
            raise TypeError("depth: must be a bool, got " + type(depth).__name__)
        self.session = _pmvs.Session(scenario, set=list(set) + STOP_RULES[stop_rules], out=out,
                                     initial_sampler=initial_sampler, image_dtype=image_dtype,
                                     depth=depth)
        sc = self.session.scenario
        self.metadata = dict(self.metadata, render_fps=sc["camera"]["rate_hz"])
        self._success = sc["success"]
        self._limit = twist_limits(sc["robot"])
        self.action_space = Box(-self._limit, self._limit, dtype=np.float64)
        # The law's sizes, from one observation of the scenario (a reset keeps the world, so
        # this costs one world's start-up, needed anyway).
        obs, _ = self.session.reset()
        h, w = obs["image"].shape
        spaces = {}
        if image_dtype == "uint8":
            spaces["image"] = Box(0, 255, (h, w), np.uint8)
        else:
            spaces["image"] = Box(0.0, 1.0, (h, w), np.float32)
        if depth:  # metres along the optical axis, 0 where nothing is seen
            spaces["depth"] = Box(0.0, np.inf, (h, w), np.float32)
        spaces["k"] = Box(np.array([0, 0, -np.inf, -np.inf]), np.full(4, np.inf), dtype=np.float64)
        for key in ("s", "error", "L"):
            if obs[key].size:
                spaces[key] = Box(-np.inf, np.inf, obs[key].shape, np.float64)
        self.observation_space = Dict(spaces)
        self._scale = (1.0, 1.0)

    def _obs(self, obs):
        out = {"image": obs["image"], "k": self._k.copy()}
        if "depth" in self.observation_space.spaces:
            out["depth"] = obs["depth"]
        for key in ("s", "error", "L"):
            if key in self.observation_space.spaces:
                out[key] = obs[key]
        return out

    def _reward(self, info):
        """-(|t| / t0 + |theta u| / r0) / 2: the pose error over the run's initial one (floored at
        the success tolerance), 0 at the goal and -1 where the run started."""
        pe = info["pose_error"]
        t, r = pe["translation_norm_mm"], pe["rotation_norm_deg"]
        t0, r0 = self._scale
        info["reward_terms"] = {"translation_mm": t, "rotation_deg": r,
                                "translation_scale_mm": t0, "rotation_scale_deg": r0}
        return -0.5 * (t / t0 + r / r0)

    def reset(self, *, seed=None, options=None):
        if HAVE_GYMNASIUM:
            super().reset(seed=seed)
        obs, info = self.session.reset(seed=seed, options=options)
        k = obs["k"]  # the controller's intrinsics: fixed over a run
        self._k = np.array([k.fx, k.fy, k.cx, k.cy])
        pe = info["pose_error"]
        self._scale = (max(pe["translation_norm_mm"], self._success["translation_mm"]),
                       max(pe["rotation_norm_deg"], self._success["rotation_deg"]))
        self._reward(info)
        info["twist"] = np.zeros(6)
        info["saturated"] = False
        return self._obs(obs), info

    def step(self, action):
        a = np.asarray(action, dtype=np.float64)
        if a.shape != (6,):
            raise ValueError(f"action: must be a camera twist of 6 numbers (vx vy vz wx wy wz), "
                             f"got shape {a.shape}")
        # Outside the box the twist is scaled down whole, keeping its direction, as
        # core/pose.h SaturateTwist saturates the free camera's (a non-finite one goes as it is:
        # the run ends non_finite, nothing is sent).
        ratio = np.max(np.abs(a) / self._limit) if np.all(np.isfinite(a)) else 1.0
        applied = a / ratio if ratio > 1 else a
        obs, _, terminated, truncated, info = self.session.step(applied)
        info["twist"] = applied
        info["saturated"] = bool(ratio > 1 or info["velocity_scale"] < 1)
        return self._obs(obs), self._reward(info), terminated, truncated, info

    def render(self):
        """The camera's RGB view (H x W x 3 uint8) with render_mode "rgb_array", else None."""
        if self.render_mode == "rgb_array":
            return self.session.render()
        return None

    def close(self):
        self.session.close()

    @property
    def summary(self):
        return self.session.summary

    @property
    def log(self):
        return self.session.log
