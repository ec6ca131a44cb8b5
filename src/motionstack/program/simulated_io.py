"""Simulated digital I/O for off-line program runs: scripted inputs, logged outputs.

The I/O file (YAML) scripts the digital inputs ``$DIN[n]``::

    inputs:
      1: [{at: 0.4, value: ON}]        # $DIN[1] turns ON 0.4 s after the start
      2: {reads: [OFF, ON, OFF]}       # successive reads of $DIN[2] return these values

A *time-scheduled* input is a list of changes in time order; its value at time ``t`` is
that of the last change at or before ``t`` (OFF before the first). A *read-list* input
returns its values one read at a time and then keeps the last. Inputs not listed read OFF.
Values are ``ON``/``OFF`` (YAML reads them as booleans) or ``true``/``false``; numbers such
as ``1`` are refused (a typo for a time is too likely).

:class:`SimulatedIO` also records every read, write, wait and hand action with its time
(:attr:`SimulatedIO.log`), and holds the outputs ``$DOUT[n]`` and the hands' state.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal, cast

from ..errors import InvalidInput, ProgramError
from ..quoting import short_repr
from .instructions import SourceRef

__all__ = ["POLL_PERIOD", "IOEvent", "TimedInput", "ReadListInput", "SimulatedIO"]

#: How often a ``WAIT FOR`` polls a read-list input, s.
POLL_PERIOD = 0.01


@dataclass(frozen=True, slots=True)
class IOEvent:
    """One logged I/O event.

    ``kind`` is ``"read"`` (``$DIN[channel]`` read ``value`` at ``t``), ``"write"``
    (``$DOUT[channel] := value``), ``"wait"`` (a WAIT FOR that began at ``t`` and ended at
    ``end``) or ``"hand"`` (hand ``channel`` closed when ``value`` is True, opened when False).
    Times in s.
    """

    t: float
    kind: Literal["read", "write", "wait", "hand"]
    channel: int
    value: bool
    end: float | None = None


@dataclass(frozen=True, slots=True)
class TimedInput:
    """An input that changes at given times: ``changes`` = ((t, value), …), t increasing, s."""

    changes: tuple[tuple[float, bool], ...]

    def value_at(self, t: float) -> bool:
        """The value at time ``t``: the last change at or before ``t`` (OFF before the first)."""
        value = False
        for at, v in self.changes:
            if at <= t:
                value = v
            else:
                break
        return value


@dataclass(frozen=True, slots=True)
class ReadListInput:
    """An input whose successive reads return ``values``, then keep returning the last one."""

    values: tuple[bool, ...]


Script = TimedInput | ReadListInput


def _bool(where: str, v: Any) -> bool:
    if isinstance(v, bool):
        return v
    if isinstance(v, str) and v.strip().upper() in ("ON", "OFF", "TRUE", "FALSE"):
        return v.strip().upper() in ("ON", "TRUE")
    hint = " (numbers are not switch states: write ON or OFF)" if isinstance(v, int | float) else ""
    raise InvalidInput(f"{where} must be ON or OFF, got {short_repr(v)}{hint}")


def _channel(where: str, key: Any) -> int:
    if isinstance(key, bool):
        raise InvalidInput(f"{where}: input number {short_repr(key)} must be an integer ≥ 1")
    if isinstance(key, str) and key.strip().isdigit():
        key = int(key.strip())
    if not isinstance(key, int) or key < 1:
        raise InvalidInput(f"{where}: input number {short_repr(key)} must be an integer ≥ 1 (the n of $DIN[n])")
    return key


def _check_channel(name: str, n: Any) -> int:
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise InvalidInput(f"`{name}` must be an integer ≥ 1, got {short_repr(n)}")
    return n


def _check_time(name: str, t: Any) -> float:
    if isinstance(t, bool) or not isinstance(t, int | float) or not math.isfinite(t):
        raise InvalidInput(f"`{name}` must be a finite time in s, got {short_repr(t)}")
    return float(t)


def _script(where: str, spec: Any) -> Script:
    if isinstance(spec, Mapping):
        unknown = [k for k in spec if k != "reads"]
        if unknown or "reads" not in spec:
            raise InvalidInput(
                f"{where}: a read-list input is {{reads: [OFF, ON, …]}}; "
                + (f"unknown field `{unknown[0]}`" if unknown else "`reads` is missing")
            )
        reads = spec["reads"]
        if not isinstance(reads, list) or not reads:
            raise InvalidInput(f"{where}: `reads` must be a non-empty list of ON/OFF, got {short_repr(reads)}")
        return ReadListInput(tuple(_bool(f"{where}: reads[{i}]", v) for i, v in enumerate(reads)))
    if isinstance(spec, list):
        if not spec:
            raise InvalidInput(f"{where}: the list of changes is empty; remove the entry (unlisted inputs read OFF)")
        changes: list[tuple[float, bool]] = []
        for i, item in enumerate(spec):
            w = f"{where}[{i}]"
            if not isinstance(item, Mapping) or set(item) != {"at", "value"}:
                raise InvalidInput(f"{w}: a change is {{at: seconds, value: ON|OFF}}, got {short_repr(item)}")
            at = item["at"]
            if isinstance(at, bool) or not isinstance(at, int | float) or not math.isfinite(at) or at < 0:
                raise InvalidInput(f"{w}: `at` must be a time ≥ 0 in s, got {short_repr(at)}")
            if changes and at <= changes[-1][0]:
                raise InvalidInput(
                    f"{w}: `at` {short_repr(at)} must be later than the previous change ({short_repr(changes[-1][0])}); "
                    "list the changes in time order"
                )
            changes.append((float(at), _bool(f"{w}: `value`", item["value"])))
        return TimedInput(tuple(changes))
    raise InvalidInput(
        f"{where}: an input is a list of changes [{{at: 0.4, value: ON}}, …] or {{reads: [OFF, ON, …]}}, got {short_repr(spec)}"
    )


def _on(v: bool) -> str:
    return "ON" if v else "OFF"


class SimulatedIO:
    """Scripted digital inputs, recorded outputs and hands.

    It holds state — the position in each read list, the outputs, the hands and the log —
    so use one instance per run (or call :meth:`reset`).

    Parameters
    ----------
    origin : str, optional
        Where the scripts came from (``"I/O file 'pack_io.yaml'"``), named in messages;
        None when no I/O was given (every input reads OFF).
    inputs : mapping of int to TimedInput or ReadListInput, optional
        The scripts by input number; use :meth:`from_dict` for the parsed file form
        (:func:`motionstack.io.load_io_script` reads a file).

    Examples
    --------
    >>> io = SimulatedIO.from_dict({"inputs": {1: [{"at": 0.4, "value": True}], 2: {"reads": [False, True]}}})
    >>> io.read(1, 0.3), io.read(1, 0.5)
    (False, True)
    >>> io.read(2, 0.0), io.read(2, 0.0), io.read(2, 0.0)
    (False, True, True)
    >>> io.wait_until(1, True, 0.1, timeout=60.0)
    0.4
    """

    def __init__(self, inputs: Mapping[int, Script] | None = None, *, origin: str | None = None) -> None:
        if origin is not None and not isinstance(origin, str):
            raise InvalidInput(f"`origin` must be a str or None, got {type(origin).__name__}")
        self.origin = origin
        scripts: dict[int, Script] = {}
        for key, spec in (inputs or {}).items():
            n = _check_channel("inputs key", key)
            if not isinstance(spec, TimedInput | ReadListInput):
                raise InvalidInput(f"`inputs[{n}]` must be a TimedInput or ReadListInput, got {type(spec).__name__}")
            scripts[n] = spec
        self._scripts = scripts
        self.reset()

    @classmethod
    def from_dict(cls, data: Any, *, origin: str = "I/O data") -> SimulatedIO:
        """Build from the parsed I/O file: ``{"inputs": {n: [...] | {"reads": [...]}}}``.

        Raises
        ------
        InvalidInput
            Naming the input and the field.
        """
        if data is None:
            return cls(origin=origin)
        if not isinstance(data, Mapping):
            raise InvalidInput(f"{origin}: must be a mapping with the key `inputs`, got {short_repr(data)}")
        unknown = [k for k in data if k != "inputs"]
        if unknown:
            raise InvalidInput(f"{origin}: unknown key `{unknown[0]}`; valid keys: inputs")
        inputs = data.get("inputs") or {}
        if not isinstance(inputs, Mapping):
            raise InvalidInput(f"{origin}: `inputs` must map input numbers to scripts, got {short_repr(inputs)}")
        scripts: dict[int, Script] = {}
        for key, spec in inputs.items():
            n = _channel(f"{origin}: inputs", key)
            if n in scripts:
                raise InvalidInput(f"{origin}: input {n} is listed twice")
            scripts[n] = _script(f"{origin}: inputs.{n}", spec)
        return cls(scripts, origin=origin)

    # ---- state ---------------------------------------------------------------------------

    def reset(self) -> None:
        """Forget reads, outputs, hands and the log: the state at the start of a run."""
        self._next_read: dict[int, int] = {}
        self._outputs: dict[int, bool] = {}
        self._hands: dict[int, bool] = {}
        self._log: list[IOEvent] = []

    @property
    def inputs(self) -> dict[int, Script]:
        """The input scripts by number (a copy)."""
        return dict(self._scripts)

    @property
    def log(self) -> tuple[IOEvent, ...]:
        """Every read, write, wait and hand event so far, in call order."""
        return tuple(self._log)

    # ---- inputs --------------------------------------------------------------------------

    def _take(self, n: int) -> bool:
        script = cast(ReadListInput, self._scripts[n])
        i = self._next_read.get(n, 0)
        self._next_read[n] = i + 1
        return script.values[min(i, len(script.values) - 1)]

    def read(self, n: int, t: float) -> bool:
        """Read ``$DIN[n]`` at time ``t`` (s); logged. A read-list input advances by one."""
        n = _check_channel("n", n)
        t = _check_time("t", t)
        script = self._scripts.get(n)
        if script is None:
            value = False
        elif isinstance(script, TimedInput):
            value = script.value_at(t)
        else:
            value = self._take(n)
        self._log.append(IOEvent(t, "read", n, value))
        return value

    def wait_until(
        self, n: int, value: bool, t_now: float, *, timeout: float = 60.0, source: SourceRef | None = None
    ) -> float:
        """The time at which ``$DIN[n] = value`` first holds, at or after ``t_now``.

        A time-scheduled input answers exactly (the time of the change, or ``t_now`` if it
        already holds). A read-list input is polled every :data:`POLL_PERIOD` (10 ms)
        from ``t_now``; each poll is a read. The wait is logged as a ``"wait"`` event.

        Parameters
        ----------
        n : int
            Input number (≥ 1).
        value : bool
            ON (True) or OFF (False).
        t_now : float
            When the wait begins, s.
        timeout : float
            Longest wait, s (> 0).
        source : SourceRef, optional
            The ``WAIT FOR`` statement, named in the error.

        Returns
        -------
        float
            The end of the wait, s, in ``[t_now, t_now + timeout]``.

        Raises
        ------
        ProgramError
            The condition does not hold within ``timeout`` (with the statement's line and
            column when ``source`` is given) — the run cannot go on.
        """
        n = _check_channel("n", n)
        t_now = _check_time("t_now", t_now)
        timeout = _check_time("timeout", timeout)
        if timeout <= 0:
            raise InvalidInput(f"`timeout` must be > 0 s, got {short_repr(timeout)}")
        if not isinstance(value, bool):
            raise InvalidInput(f"`value` must be True (ON) or False (OFF), got {short_repr(value)}")
        script = self._scripts.get(n)
        end: float | None = None
        why = ""
        fix = "change the I/O file or the program"
        if script is None:
            end = t_now if value is False else None
            if self.origin is None:
                why = f"no I/O file was given, so $DIN[{n}] always reads OFF"
                fix = "give one with `--io FILE` (CLI), `io=` (Python) or as PROGRAM_io.yaml beside the program"
            else:
                why = f"$DIN[{n}] is not in the {self.origin}, so it always reads OFF"
        elif isinstance(script, TimedInput):
            if script.value_at(t_now) == value:
                end = t_now
            else:
                end = next((at for at, v in script.changes if at > t_now and v == value), None)
            last_at, last_v = script.changes[-1]
            why = f"$DIN[{n}] last changes at {last_at:g} s, to {_on(last_v)}"
            if end is not None and end > t_now + timeout:
                why = f"$DIN[{n}] becomes {_on(value)} only at {end:g} s"
                end = None
        else:
            polls = int(math.floor(timeout / POLL_PERIOD + 1e-9)) + 1
            remaining = len(script.values) - self._next_read.get(n, 0)
            for k in range(max(min(polls, remaining), 1)):
                t = t_now + k * POLL_PERIOD
                got = self._take(n)
                self._log.append(IOEvent(t, "read", n, got))
                if got == value:
                    end = t
                    break
            if polls < remaining:
                why = (f"$DIN[{n}] is polled every {POLL_PERIOD * 1e3:g} ms and its scripted reads do not "
                       f"give {_on(value)} within {polls} polls")
            else:
                why = f"the scripted reads of $DIN[{n}] end with {_on(script.values[-1])}"
        if end is None:
            raise ProgramError(
                f"WAIT FOR $DIN[{n}] = {_on(value)} never holds within the {timeout:g} s timeout "
                f"(waiting from t = {t_now:.3f} s): {why} — {fix}",
                location=None if source is None else source.location,
            )
        self._log.append(IOEvent(t_now, "wait", n, value, end))
        return end

    # ---- outputs and hands ---------------------------------------------------------------

    def write(self, n: int, value: bool, t: float) -> None:
        """Set ``$DOUT[n] := value`` at time ``t`` (s); logged."""
        n = _check_channel("n", n)
        t = _check_time("t", t)
        if not isinstance(value, bool):
            raise InvalidInput(f"`value` must be True (ON) or False (OFF), got {short_repr(value)}")
        self._outputs[n] = value
        self._log.append(IOEvent(t, "write", n, value))

    def output(self, n: int) -> bool:
        """The last value written to ``$DOUT[n]`` (OFF if never written)."""
        return self._outputs.get(_check_channel("n", n), False)

    def hand(self, n: int, action: Literal["open", "close"], t: float) -> None:
        """``OPEN HAND n`` / ``CLOSE HAND n`` at time ``t`` (s); logged."""
        n = _check_channel("n", n)
        t = _check_time("t", t)
        if action not in ("open", "close"):
            raise InvalidInput(f"`action` must be 'open' or 'close', got {short_repr(action)}")
        self._hands[n] = action == "close"
        self._log.append(IOEvent(t, "hand", n, action == "close"))

    def hand_closed(self, n: int) -> bool:
        """Whether hand ``n`` is closed (hands start open)."""
        return self._hands.get(_check_channel("n", n), False)

    def __repr__(self) -> str:
        return f"SimulatedIO(inputs={short_repr(self._scripts, limit=200)}, origin={self.origin!r})"
