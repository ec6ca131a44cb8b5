"""The program executor: motion instructions → planned segments on the program clock →
1 ms samples → verification → axis-controller simulation → :class:`RunResult`.

It consumes the interpreter's instructions one at a time (so ``IF $DIN[n]`` reads the I/O
at the time the robot gets there), plans each motion from the configuration the previous
one ends in (joint laws; Cartesian lines and arcs inverted every generator period), places
it on the program clock (over-flying ``MOVEFLY`` segments), and samples, verifies and
simulates the timeline chunk by chunk as it becomes final (:mod:`.run_stream`), so a long
run needs bounded memory. Every problem found keeps its category (``LimitViolation``,
``Unreachable``, ``InvalidInput``, …) and is also a :class:`~motionstack.ProgramError`
located at the program line that caused it (:func:`motionstack.errors.located`); a motion
from no program (a planned path) carries no location.

Bounded time and memory (the sample budget, :mod:`motionstack.budget`): before anything
is sampled, each ``DELAY``, I/O wait, motion and AL ``with duration`` is checked against
``settings.max_samples`` controller periods; after the first cycle of a ``BEGIN CYCLE``
body, the whole run (cycles × that cycle) is estimated and checked against the total cap
(:func:`~motionstack.execute.run_stream.total_sample_limit`: the memory budget without a
sink); a first cycle that makes no motion and takes no time is refused at once (repeating
it would spin), as are more than :data:`MAX_IDLE_CYCLES` such cycles in a row later on.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import replace
from typing import Any

import numpy as np

from ..budget import check_sample_budget, sample_count
from ..cartesian import OverflownPoses, PoseTrajectory, TimedPosePath
from ..errors import InvalidInput, LimitViolation, MotionError, ProgramError
from ..joint import point_to_point
from ..limits import JointLimits, evaluate, joint_constraints
from ..program import SimulatedIO
from ..program import instructions as ins
from ..robot import Robot
from ..trajectory import JointSamples
from ..validation import FloatArray
from .cartesian_motion import plan_pose, pose_ramps
from .collision_watch import CollisionWatch
from .fly_replan import replan_fly
from .joint_vias import plan_joint_vias
from .path_motion import PathMotion, path_waypoints, plan_path_segment
from .pose_following import follow
from .results import Event, RunResult, Sink
from .run_stream import STREAM_HINT, RunStream, total_sample_limit
from .settings import ExecutionSettings
from .start import StartSpec, start_configuration
from .targets import at_source, program_error, target_joints, target_label, target_pose
from .timeline import Segment, Timeline, fly_overlap
from .torque_retiming import RETIME_TARGET, effective_dynamics, retime_segment, torque_constraint
from .verification import joint_units, missing_limits_message

__all__ = ["InstructionSource", "MAX_IDLE_CYCLES", "execute_instructions"]

#: Consecutive cycles (after the first) that make no motion and take no time before the
#: run is refused as spinning.
MAX_IDLE_CYCLES = 1000

#: ``factory(clock) -> instructions``: the interpreter, given the program clock to read.
InstructionSource = Callable[[Callable[[], float]], Iterable[ins.Instruction]]


class _Executor:
    """Consumes instructions one at a time, keeping the robot state and the program clock."""

    def __init__(self, robot: Robot, settings: ExecutionSettings, io: SimulatedIO, q_start: FloatArray | None,
                 sink: Sink | None = None, cycles: int | None = None, collision: CollisionWatch | None = None) -> None:
        self.robot = robot
        self.collision = collision
        self.sink = sink
        self.cycles = cycles
        self.stream: RunStream | None = None
        self.flushed = 0.0  # the timeline is sampled up to here, s
        self.first_instruction: ins.SourceRef | None = None
        self.cycle_segments = 0  # segments planned when the current cycle started
        self.idle_cycles = 0
        self.settings = settings
        self.io = io
        # configuration at the end of the planned motions; None until the first motion
        # when the run starts at the first destination ('first')
        self.q: FloatArray | None = q_start
        self.q_init: FloatArray | None = q_start
        self.first_source: ins.SourceRef | None = None  # the first motion, to locate early problems
        self.moves = 0
        self.t = 0.0  # when the robot is next free
        self.t_interp = 0.0  # the program clock the interpreter sees
        self.segments: list[Segment] = []
        self.events: list[Event] = []
        self.cycle_starts: list[float] = []
        self.warnings: list[str] = []
        self.pending_fly: Segment | None = None
        self.base_limits = robot.limits  # checked at the first motion, which needs them
        retiming = effective_dynamics(robot, settings.dynamics) == "retime"
        # a retiming run keeps the torques of an over-fly's superposition within the limits too
        self.fly_extra = (torque_constraint(robot, fraction=RETIME_TARGET),) if retiming else ()

    # -- helpers ---------------------------------------------------------------------
    def clock(self) -> float:
        """The program time the interpreter sees, s."""
        return self.t_interp

    def _event(self, kind: str, t: float, source: ins.SourceRef | None, **detail: Any) -> None:
        self.events.append(Event(float(t), None if source is None else int(source.line), kind, detail))

    def _joint_limits(self, move: ins.Move | PathMotion) -> JointLimits:
        lim = self.base_limits
        acc = min(move.acc_override, move.dec_override)
        jerk = lim.jerk if lim.jerk is not None else lim.acceleration * self.settings.jerk_factor
        return JointLimits(position_min=lim.position_min, position_max=lim.position_max,
                           velocity=lim.velocity * move.speed_override, acceleration=lim.acceleration * acc,
                           jerk=jerk * acc)

    def _check_span(self, seconds: float, what: str, hint: str, source: ins.SourceRef | None) -> None:
        """Refuse, before any sampling, a single stretch longer than the sample budget."""
        try:
            check_sample_budget(sample_count(seconds, self.settings.micro_period), dof=self.robot.dof, what=what,
                                max_samples=self.settings.max_samples, hint=hint)
        except InvalidInput as exc:
            raise at_source(exc, source)  # noqa: B904 - located() makes `exc` the cause

    def _cycle_start(self, instr: ins.CycleStart) -> None:
        """Refuse a motionless cycle, and a run whose cycles would exceed the budget."""
        if self.cycle_starts:
            begun = self.cycle_starts[-1]
            idle = len(self.segments) == self.cycle_segments and self.t <= begun
            first = len(self.cycle_starts) == 1
            self.idle_cycles = self.idle_cycles + 1 if idle else 0
            if idle and (first or self.idle_cycles > MAX_IDLE_CYCLES):
                which = "its first pass" if first else f"{self.idle_cycles} cycles in a row"
                raise program_error(
                    f"the BEGIN CYCLE body makes no motion and takes no time ({which}): repeating it"
                    f"{'' if self.cycles is None else f' {self.cycles:,} times'} would spin without end — "
                    "add a motion or a DELAY to the cycle, or run 1 cycle", instr.source)
            limit = total_sample_limit(self.settings, self.sink is not None)
            if first and self.cycles is not None and limit is not None:
                period = self.t - begun
                check_sample_budget(sample_count(begun + self.cycles * period, self.settings.micro_period),
                                    dof=self.robot.dof, max_samples=limit,
                                    what=f"{self.cycles:,} cycles of {period:.4g} s",
                                    hint=STREAM_HINT)
        self.cycle_segments = len(self.segments)
        self.cycle_starts.append(self.t)

    def _maybe_flush(self) -> None:
        """Sample, verify and deliver the final part of the timeline once it fills a chunk."""
        if self.moves == 0 or self.q_init is None:
            return  # until the first motion, a violation could not be located
        final = self.pending_fly.t0 if self.pending_fly is not None else self.t
        if final - self.flushed >= self.settings.chunk_samples * self.settings.micro_period:
            self.open_stream().flush(final, self.first_source)
            self.flushed = final

    def open_stream(self) -> RunStream:
        """The run's stream (created at the first flush, once the start configuration is known)."""
        if self.stream is None:
            self.stream = RunStream(self.robot, self.settings, self.base_limits, self.q_init, self.segments, self.sink,
                                    self.collision)
        return self.stream

    # -- instructions ------------------------------------------------------------------
    def run(self, instr: ins.Instruction) -> None:
        """Execute one instruction: plan a motion, or advance the clock for waits, I/O and hands."""
        if self.first_instruction is None:
            self.first_instruction = instr.source
        if isinstance(instr, ins.Move):
            self._move(instr)
        elif isinstance(instr, PathMotion):
            self._path(instr)
        elif isinstance(instr, ins.CycleStart):  # the budget of the cycles asked for: an argument error
            self.pending_fly = None
            self._cycle_start(instr)
            self.t_interp = self.t
        else:
            try:
                self._other(instr)
            except MotionError as exc:  # e.g. an I/O channel or a frame the simulated cell refuses
                raise at_source(exc, instr.source)  # noqa: B904 - located() makes `exc` the cause
        self._maybe_flush()

    def _other(self, instr: ins.Instruction) -> None:
        # anything but a motion ends a pending fly: that motion simply completes
        self.pending_fly = None
        src = instr.source
        if isinstance(instr, ins.Hand):
            self._event("hand", self.t, src, hand=instr.hand, action=instr.action)
            if hasattr(self.io, "hand"):
                self.io.hand(instr.hand, instr.action, self.t)
            self.t += self.settings.hand_time
        elif isinstance(instr, ins.Delay):
            self._check_span(float(instr.seconds), f"holding still for {float(instr.seconds):.4g} s", "shorten the wait", src)
            self._event("wait", self.t, src, reason="delay", seconds=instr.seconds)
            self.t += float(instr.seconds)
        elif isinstance(instr, ins.WaitFor):
            t_end = self.io.wait_until(instr.input, instr.value, self.t, timeout=instr.timeout, source=src)
            self._check_span(float(t_end) - self.t, f"waiting {float(t_end) - self.t:.4g} s for $DIN[{instr.input}]",
                             "shorten the wait", src)
            self._event("wait", self.t, src, reason=f"$DIN[{instr.input}] = {'ON' if instr.value else 'OFF'}",
                        seconds=round(float(t_end) - self.t, 6))
            self.t = float(t_end)
        elif isinstance(instr, ins.SetOutput):
            self.io.write(instr.output, instr.value, self.t)
            self._event("io", self.t, src, output=instr.output, value="ON" if instr.value else "OFF")
        elif isinstance(instr, ins.SetFrame):
            self.robot = self.robot.with_base(instr.T) if instr.frame == "base" else self.robot.with_tool(instr.T)
            self._event("io", self.t, src, frame=instr.frame)
        elif isinstance(instr, ins.SetPayload):
            self._set_payload(instr, src)
        self.t_interp = self.t

    def _set_payload(self, instr: ins.SetPayload, src: ins.SourceRef | None) -> None:
        """``$TOOL_MASS``/``$TOOL_CNTR``: the load the tool carries from the next motion on."""
        held = self.robot.payload
        mass = instr.mass if instr.mass is not None else (0.0 if held is None else held.mass)
        com = instr.com if instr.com is not None else (np.zeros(3) if held is None else held.com)
        try:
            self.robot = self.robot.with_payload(mass, com=com)
        except MotionError as exc:
            raise at_source(exc, src)  # noqa: B904 - located() makes `exc` the cause
        self._event("io", self.t, src, payload_kg=round(float(mass), 6),
                    payload_com_m=[round(float(c), 6) for c in com])

    def _begin_motion(self, src: ins.SourceRef | None) -> None:
        self.moves += 1
        if self.base_limits.velocity is None or self.base_limits.acceleration is None:
            raise program_error(missing_limits_message(self.robot), src, category=InvalidInput)
        if self.first_source is None:
            self.first_source = src

    def _path(self, motion: PathMotion) -> None:
        """A planned joint path: stop-and-go along its edges, then like any motion."""
        src = motion.source
        self._begin_motion(src)
        try:
            if self.q is None:  # start='first': the robot stands at the path's first waypoint
                self.q = self.q_init = self._in_range(path_waypoints(self.robot, motion)[0].copy(), src)
            seg = plan_path_segment(self.robot, self.q, motion, self._joint_limits(motion))
            if seg is not None:
                self._retime(seg, motion)
                self._check_span(seg.duration, f"a path motion lasting {seg.duration:.4g} s", "speed it up", src)
        except MotionError as exc:
            raise at_source(exc, src)  # noqa: B904 - located() makes `exc` the cause
        if seg is None:
            self._event("move_start", self.t, src, motion="path", target=motion.label)
            self._event("move_end", self.t, src, motion="path")
            self.t_interp = self.t
            return
        self._place(seg, "path", motion.label, fly=False, advance=False)

    def _move(self, move: ins.Move) -> None:
        src = move.source
        self._begin_motion(src)
        try:
            if self.q is None:
                # start='first': the robot starts at the program's first destination
                self.q = self.q_init = self._first_configuration(move)
                self._event("move_start", 0.0, src, target=target_label(move.target), note="start pose")
                self._event("move_end", 0.0, src, target=target_label(move.target))
                self.t_interp = self.t
                return
            if move.duration is not None:
                self._check_span(move.duration, f"a motion lasting {move.duration:.4g} s", "shorten its duration", src)
            prev = self.pending_fly
            if prev is not None and prev.pose is not None and move.kind != "joint" and self.segments[-1] is prev:
                if self._cartesian_overfly(prev, move):
                    return
            seg = self._plan(move)
            if seg is not None:
                self._retime(seg, move)
                self._check_span(seg.duration, f"a motion lasting {seg.duration:.4g} s", "speed it up", src)
        except MotionError as exc:
            raise at_source(exc, src)  # noqa: B904 - located() makes `exc` the cause
        if seg is None:  # already there
            self._event("move_start", self.t, src, target=target_label(move.target))
            self._event("move_end", self.t, src, target=target_label(move.target))
            self.t_interp = self.t
            return
        simple = move.kind == "joint" and not move.vias and move.duration is None  # a plain point-to-point
        self._place(seg, move.kind, target_label(move.target), fly=move.fly, advance=move.advance,
                    replan=self._joint_limits(move) if simple else None)

    def _place(self, seg: Segment, kind: str, label: str, *, fly: bool, advance: bool,
               replan: JointLimits | None = None) -> None:
        """Put a planned motion on the program clock (after, or over-flying, the previous one);
        ``replan``: the limits of a point-to-point joint motion, which an over-fly may re-plan."""
        src = seg.source
        t0 = self.t
        if self.pending_fly is not None:
            prev = self.pending_fly
            overlap = fly_overlap(prev, seg, self.base_limits, extra=self.fly_extra)
            again = None  # joint → joint: re-plan from the moving state where that is faster
            if (replan is not None and self.settings.fly_mode == "fastest" and prev.kind == seg.kind == "joint"
                    and seg.retimed is None and self.segments[-1] is prev):
                again = replan_fly(prev, seg, overlap, replan, extra=self.fly_extra,
                                   micro_period=self.settings.micro_period)
            if again is not None:
                prev.traj, prev.q1 = again.first, again.q_cut
                seg.traj, seg.q0 = again.second, again.q_cut
                t0 = prev.t1
                self._event("fly", t0 + 0.5 * overlap, prev.source, overlap=round(overlap, 6), method="replan",
                            saved=round(again.saved, 6))
            else:
                t0 = prev.t1 - overlap
                self._event("fly", prev.t1 - 0.5 * overlap, prev.source, overlap=round(overlap, 6),
                            method="superpose")
        seg.t0 = t0
        self.segments.append(seg)
        if seg.retimed is not None:
            self._event("retime", t0, src, motion=kind, **seg.retimed.event_detail())
        self._event("move_start", t0, src, motion=kind, target=label)
        if not fly:
            self._event("move_end", seg.t1, src, motion=kind)
        self.t = seg.t1
        self.q = seg.q1
        self.pending_fly = seg if fly else None
        self.t_interp = t0 if advance else seg.t1

    def _retime(self, seg: Segment, move: ins.Move | PathMotion) -> None:
        """Slow ``seg`` down where its torques would exceed the limits (``dynamics='retime'``)."""
        lim = self._joint_limits(move) if seg.kind in ("joint", "path") else self.base_limits
        if retime_segment(self.robot, seg, lim, self.settings) and getattr(move, "duration", None) is not None:
            res = seg.retimed
            self.warnings.append(f"line {move.source.line}: the motion lasts {res.duration:.4g} s instead of the "
                                 f"{move.duration:.4g} s asked for: slowed down for joint {res.joint}'s torque limit")

    def _first_configuration(self, move: ins.Move) -> FloatArray:
        """The configuration of the first destination (start='first'), within the joint range."""
        target = move.target
        if isinstance(target, ins.JointTarget):
            q = target_joints(self.robot, np.zeros(self.robot.dof), target, move.source)
        elif isinstance(target, (ins.PoseTarget, ins.NearTarget)):
            T, cfg = target_pose(self.robot, np.zeros(self.robot.dof), target, move.source)
            q = self.robot.ik(T, config=cfg).unwrap()
        else:
            raise program_error("with start 'first' the first motion must go to an absolute position "
                                "(JOINTPOS or POSITION) — or start from 'home'", move.source)
        return self._in_range(q, move.source)

    def _in_range(self, q: FloatArray, source: ins.SourceRef | None) -> FloatArray:
        """``q`` if it lies within the joint range, else a located error (joint from 1)."""
        z = np.zeros((1, q.shape[0]))
        report = evaluate(joint_constraints(self.base_limits, quantities=("position",), units=joint_units(self.robot)),
                          JointSamples(np.zeros(1), q[None, :], z, z, z))
        v = report.first_violation()
        if v is not None:
            raise program_error(f"the destination lies outside the joint range: {replace(v, time=None).describe()}",
                                source, category=LimitViolation)
        return q

    def _plan(self, move: ins.Move) -> Segment | None:
        robot, q0, src = self.robot, self.q, move.source
        lim = self._joint_limits(move)
        if move.kind == "joint":
            if move.vias:
                return plan_joint_vias(robot, q0, move, lim)
            q1 = self._in_range(target_joints(robot, q0, move.target, src), src)
            if np.allclose(q1, q0, atol=1e-12):
                return None
            traj = point_to_point(q0, q1, limits=lim, law="double_s", duration=move.duration)
            return Segment(0.0, traj, q0, q1, src, "joint", move.fly, target_label(move.target))
        pose_traj = self._plan_pose(move)
        if pose_traj is None:
            return None
        return self._follow(pose_traj, q0, move)

    def _plan_pose(self, move: ins.Move) -> TimedPosePath | None:
        pose_traj = plan_pose(self.robot, self.q, move, self.settings)
        if pose_traj is not None:
            self._check_span(pose_traj.duration, f"a {move.kind} motion lasting {pose_traj.duration:.4g} s",
                             "raise its speed ($LIN_SPD)", move.source)
        return pose_traj

    def _follow(self, pose_traj: PoseTrajectory, q0: FloatArray, move: ins.Move,
                source: ins.SourceRef | None = None) -> Segment:
        src = source or move.source
        res = follow(self.robot, pose_traj, period=self.settings.period, micro_period=self.settings.micro_period, q0=q0)
        self.warnings += [f"line {src.line}: {w}" for w in res.warnings]
        seg = Segment(0.0, res.trajectory, q0, res.q_generator[-1], src, move.kind, move.fly, target_label(move.target))
        seg.pose = pose_traj if res.time_scale == 1.0 else None
        return seg

    def _cartesian_overfly(self, prev: Segment, move: ins.Move) -> bool:
        """MOVEFLY between two Cartesian motions: superpose them in Cartesian space ([Niku, §5.6])."""
        second = self._plan_pose(move)
        if second is None:
            return False
        first = prev.pose
        overlap = min(pose_ramps(first)[1], pose_ramps(second)[0], 0.5 * first.duration, 0.5 * second.duration)
        if overlap <= 1e-4:
            return False
        combined = OverflownPoses(first, second, overlap)
        seg = self._follow(combined, prev.q0, move, source=prev.source)
        scale = seg.duration / combined.duration
        seg.kind = prev.kind
        self._retime(seg, move)
        warp = seg.retimed

        def when(x: float) -> float:  # the combined poses' time x on the segment's clock
            return float(warp.time_of(x * scale)) if warp is not None else x * scale

        seg.t0 = prev.t0
        self.segments[-1] = seg
        if warp is not None:
            self._event("retime", prev.t0, prev.source, motion=prev.kind, **warp.event_detail())
        fly_at = first.duration - 0.5 * overlap
        self._event("fly", prev.t0 + when(fly_at), prev.source,
                    overlap=round(overlap * scale if warp is None else when(fly_at + 0.5 * overlap) - when(fly_at - 0.5 * overlap), 6))
        self._event("move_start", prev.t0 + when(combined.offset), move.source, motion=move.kind,
                    target=target_label(move.target))
        if not move.fly:
            self._event("move_end", seg.t1, move.source, motion=move.kind)
        self.t = seg.t1
        self.q = seg.q1
        self.pending_fly = seg if move.fly else None
        self.t_interp = prev.t0 + when(combined.offset) if move.advance else seg.t1
        return True


def execute_instructions(
    robot: Robot,
    instructions_factory: InstructionSource,
    *,
    io: SimulatedIO | None = None,
    settings: ExecutionSettings | None = None,
    start: StartSpec = "home",
    sink: Sink | None = None,
    cycles: int | None = None,
    scene: Any | None = None,
) -> RunResult:
    """Run the instructions produced by ``instructions_factory(clock)`` on ``robot``.

    Parameters
    ----------
    robot : Robot
        Needs joint velocity and acceleration limits; torques and the controller
        simulation need a dynamic model.
    instructions_factory : callable
        ``factory(clock)`` returns an iterable of motion instructions
        (:mod:`motionstack.program.instructions`, and :class:`~motionstack.execute.PathMotion`
        for planned joint paths); ``clock()`` is the program time (s) the interpreter
        should see when it asks for the next instruction.
    io : SimulatedIO, optional
        The simulated digital I/O (inputs scripted, outputs logged); default: a fresh one
        whose inputs all read OFF.
    settings : ExecutionSettings, optional
        Periods, default Cartesian limits, the controller, the sample budget and the
        chunk size (default settings if omitted).
    start : {'home', 'first'} or array_like
        Start configuration: the robot's home, the first destination (the first motion
        takes no time), or joint values (rad, m). Position names need
        :func:`run_program`, which knows the positions.
    sink : callable, optional
        ``sink(chunk)`` receives the run's :class:`~motionstack.execute.RunChunk` s in
        time order (bounded memory); the result then holds no samples. Chunks handed
        over before an error belong to a run that failed.
    cycles : int, optional
        How many cycles the instructions hold (for the budget estimate after the first).
    scene : Scene or path-like, optional
        A :class:`motionstack.plan.Scene` beside the run: every controller sample is
        checked for collision with its obstacles (:class:`~motionstack.execute.CollisionWatch`).

    Returns
    -------
    RunResult
        A trajectory (the run's timeline) with its samples, events, cycle times and the
        ``report`` of the joint limits over every controller sample.

    Raises
    ------
    MotionError
        Any planning, limit, tracking, I/O, budget or collision problem keeps its class
        (:class:`~motionstack.LimitViolation`, :class:`~motionstack.Unreachable`,
        :class:`~motionstack.InvalidInput`, …) and is also a :class:`~motionstack.ProgramError`
        whose ``location`` is the instruction's program line and column; an instruction
        from no program (``source`` None) gives no location.
    InvalidInput
        A bad ``start`` or ``scene`` (or one for another robot), or cycles × samples beyond the budget.

    Examples
    --------
    >>> import numpy as np
    >>> from motionstack.program import instructions as ins
    >>> from motionstack.robot import load_robot
    >>> arm = load_robot("puma560")
    >>> go = ins.Move("joint", ins.JointTarget(np.array([0.2, -0.5, 0.4, 0.0, 0.6, 0.0])), ins.SourceRef(1))
    >>> res = execute_instructions(arm, lambda clock: [go], start=np.zeros(6))
    >>> res.duration > 0, res.peak_fraction("velocity") <= 1.0, res.sample([0.0, res.duration]).q.shape
    (True, True, (2, 6))
    """
    settings = ExecutionSettings() if settings is None else settings
    if not isinstance(settings, ExecutionSettings):
        raise InvalidInput(f"`settings` must be an ExecutionSettings, got {type(settings).__name__}")
    if sink is not None and not callable(sink):
        raise InvalidInput(f"`sink` must be a callable receiving RunChunk objects, got {type(sink).__name__}")
    if cycles is not None and (isinstance(cycles, bool) or not isinstance(cycles, int) or cycles < 1):
        raise InvalidInput(f"`cycles` must be a positive integer, got {cycles!r}")
    collision = CollisionWatch(robot, scene) if scene is not None else None
    io = SimulatedIO() if io is None else io
    ex = _Executor(robot, settings, io, start_configuration(robot, start), sink=sink, cycles=cycles, collision=collision)
    for instr in instructions_factory(ex.clock):
        ex.run(instr)
    if ex.moves == 0 or ex.q_init is None:
        if ex.first_instruction is not None:
            raise program_error("the program makes no motion", ex.first_instruction)
        raise ProgramError("the program makes no motion")
    end = max(ex.t, max((s.t1 for s in ex.segments), default=0.0))
    stream = ex.open_stream()
    stream.finish(end, ex.first_source)
    samples, torque, controller = stream.held()
    starts = ex.cycle_starts or [0.0]
    cycle_times = tuple(float(b - a) for a, b in zip(starts, [*starts[1:], end], strict=True))
    report = stream.report()
    tau = report.peak_fractions().get("torque")
    if stream.dynamics == "off" and tau is not None and tau.size and float(np.max(tau)) > 1.0 + 1e-9:
        ex.warnings.append(f"torques were not checked (dynamics 'off'): they reach {float(np.max(tau)):.3g}× a limit")
    if not robot.has_dynamics:   # said once, never a silent null
        ex.warnings.append(f"{robot.name} has no inertial model: torques were not checked and the axis controllers "
                           "were not simulated (no tracking error) — give the links' inertias (a URDF with "
                           "<inertial>) to verify them")
    elif robot.limits.torque is None and stream.dynamics != "off":
        ex.warnings.append(f"{robot.name} has no torque limits: torques were computed, not checked — give them "
                           "with `--limits FILE` (torque: […]) or `with_limits`")
    return RunResult(trajectory=Timeline(ex.q_init, ex.segments, stream.end_time), samples=samples, torque=torque,
                     controller=controller, events=tuple(sorted(ex.events, key=lambda e: e.t)),
                     cycle_times=cycle_times, report=report, tracking_error=stream.tracking_error(),
                     warnings=tuple(ex.warnings), segments=tuple(ex.segments), sample_count=stream.count,
                     joint_names=tuple(robot.joint_names))
