"""Scenario schema (SPEC §6), loading with errors that name the file and the key."""

from __future__ import annotations

import difflib
import math
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from controllers.shapes import loose, rotate, slot_points
from sim.errors import ScenarioError


class _Strict(BaseModel):
    # NaN and infinities are never a valid length, speed or value
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


MAX_SIDE = 1e5  # beyond this, float32-scale physics and k-d trees lose their meaning
SUBSTEP_FRACTION = 0.5  # of a disc's radius: the most one physics substep may move it


# every length and coordinate is bounded: a world side is at most MAX_SIDE
Coord = Annotated[float, Field(ge=-1e6, le=1e6)]
Length = Annotated[float, Field(gt=0, le=1e6)]
Vec2 = tuple[Coord, Coord]


class World(_Strict):
    size: tuple[float, float] = (100.0, 100.0)

    @field_validator("size")
    @classmethod
    def _positive(cls, v: tuple[float, float]) -> tuple[float, float]:
        if v[0] <= 0 or v[1] <= 0:
            raise ValueError("width and height must be > 0")
        if v[0] > MAX_SIDE or v[1] > MAX_SIDE:
            raise ValueError(f"width and height must be <= {MAX_SIDE:g}")
        return v


class RobotSpec(_Strict):
    id: int = Field(ge=0, lt=2**62)
    value: float = Field(ge=-1e300, le=1e300)
    position: Vec2


class AddedRobot(RobotSpec):
    """A robot added by an event: at ``position``, or with ``beside_rank: K`` at the
    nearest free spot beside the live robot of rank K then (0 the min, -1 the max), so
    that one file suits every seed."""

    position: Vec2 | None = None
    beside_rank: int | None = None

    @model_validator(mode="after")
    def _where(self) -> AddedRobot:
        if (self.position is None) == (self.beside_rank is None):
            raise ValueError("give exactly one of position or beside_rank")
        return self


class Robots(_Strict):
    count: int | None = Field(default=None, ge=2, le=1_000_000)
    radius: float = Field(default=0.5, gt=0, le=1e4)
    speed: float = Field(default=1.0, ge=1e-6, le=1e4)  # slower: no finite bound
    comm_range: float = Field(default=25.0, gt=0, le=1e6)
    sense_range: float = Field(default=5.0, gt=0, le=1e6)
    placement: Literal["random"] = "random"
    fit_line: bool = True
    list: tuple[RobotSpec, ...] | None = None

    @model_validator(mode="after")
    def _count_or_list(self) -> Robots:
        if self.list is None and self.count is None:
            raise ValueError("give either robots.count or robots.list")
        if self.list is not None and len(self.list) < 2:
            raise ValueError("robots.list needs at least 2 robots")
        if self.comm_range <= 2 * self.radius:
            raise ValueError("comm_range must be larger than 2 * radius")
        return self


class OrcaSection(_Strict):
    """ORCA's own parameters (``avoidance.method: orca``), in rounds and world units."""

    time_horizon: float = Field(default=3.0, gt=0, le=1e6)
    time_horizon_obst: float = Field(default=1.5, gt=0, le=1e6)
    neighbor_dist: float = Field(default=5.0, gt=0, le=1e6)
    max_neighbors: int = Field(default=10, ge=1, le=10_000)
    padding: float = Field(default=0.05, ge=0, le=1e6)


class Avoidance(_Strict):
    method: Literal["none", "fgm", "orca"] = "fgm"
    alpha: float = Field(default=1.0, ge=0)
    beta: float = Field(default=1.0, ge=0)
    fov_deg: float = Field(default=180.0, gt=0, le=360)
    margin: float = Field(default=0.1, ge=0)
    # the experimental line-of-sight rule's first home; it is a sorting rule, and
    # sorting.line_of_sight, when given, overrides this (see Scenario.line_of_sight)
    line_of_sight: bool = False
    orca: OrcaSection = OrcaSection()


class Sorting(_Strict):
    # paper: Zhou et al.'s operations and midpoint goal, unchanged (Table 1 uses it);
    # slots: the same operations plus long jumps, path robots aiming at their rank's slot
    rule: Literal["paper", "slots"] = "slots"
    # a path robot aims at the mean of the midpoints of its k-th path neighbours before and
    # after it, k = 1..goal_pairs, as far as both are heard; 1 is the paper's midpoint rule
    goal_pairs: int = Field(default=1, ge=1)
    # experimental: a robot takes a new parent only if no path robot it senses lies across
    # the segment to it (see the README); off by default, which is the paper's algorithm.
    # None: as avoidance.line_of_sight says (where older files set it)
    line_of_sight: bool | None = None


class Formation(_Strict):
    """SPEC §10: what the swarm sorts itself into. ``spacing`` (centre distance between
    neighbours along the shape) is for the ring, square and spiral; the line's is set by
    its two ends."""

    shape: Literal["line", "ring", "square", "spiral"] = "line"
    spacing: float | None = Field(default=None, gt=0, le=1e6)


class Bus(_Strict):
    drop: float = Field(default=0.0, ge=0, le=1)
    delay: int = Field(default=0, ge=0)


class Sensing(_Strict):
    noise: float = Field(default=0.0, ge=0)


class Physics(_Strict):
    round_dt: float = Field(default=0.1, gt=0)
    substeps: int = Field(default=4, ge=1)
    solid: bool = True
    # how a disc follows its command (sim/world.py): SPEC §3's joint to a control body, or
    # a force servo, the same in free motion and three to five times as fast to step
    drive: Literal["joint", "servo"] = "joint"


class Stop(_Strict):
    max_rounds: int = Field(default=5000, ge=1, le=10_000_000)
    tolerance: float = Field(default=0.05, gt=0)
    # goal: stop when converged (SPEC §7); line: when the line is formed (SPEC §4.5)
    until: Literal["goal", "line"] = "goal"
    line_tolerance: float | None = Field(default=None, gt=0)  # None: robots.radius


class CircleObstacle(_Strict):
    center: Vec2
    radius: Length


class Obstacle(_Strict):
    polygon: tuple[Vec2, ...] | None = None
    circle: CircleObstacle | None = None

    @model_validator(mode="after")
    def _one_shape(self) -> Obstacle:
        if (self.polygon is None) == (self.circle is None):
            raise ValueError("an obstacle is exactly one of polygon or circle")
        if self.polygon is not None and len(self.polygon) < 3:
            raise ValueError("a polygon needs at least 3 points")
        return self


class Event(_Strict):
    round: int = Field(ge=0)
    remove: tuple[int, ...] = ()
    # by rank among the robots alive at that round, smallest key first: 0 is the current
    # minimum, -1 the current maximum (for sweeps over seeds, where ids do not say which)
    remove_rank: tuple[int, ...] = ()
    add: tuple[AddedRobot, ...] = ()


class Scenario(_Strict):
    name: str = ""
    seed: int = Field(default=0, ge=0, lt=2**63)
    world: World = World()
    robots: Robots
    avoidance: Avoidance = Avoidance()
    sorting: Sorting = Sorting()
    bus: Bus = Bus()
    sensing: Sensing = Sensing()
    physics: Physics = Physics()
    stop: Stop = Stop()
    formation: Formation = Formation()
    obstacles: tuple[Obstacle, ...] = ()
    events: tuple[Event, ...] = ()

    @property
    def spacing(self) -> float:
        """The formation's spacing: as given, or touching plus the margin plus 0.1."""
        given = self.formation.spacing
        return given if given is not None else 2 * self.robots.radius + self.avoidance.margin + 0.1

    @property
    def shaped(self) -> bool:
        """Whether the formation is a shape other than the line (SPEC §10)."""
        return self.formation.shape != "line"

    @property
    def line_of_sight(self) -> bool:
        """The line-of-sight rule: ``sorting.line_of_sight``, or where it is not given,
        ``avoidance.line_of_sight``."""
        own = self.sorting.line_of_sight
        return own if own is not None else self.avoidance.line_of_sight

    @property
    def n(self) -> int:
        return len(self.robots.list) if self.robots.list is not None else int(self.robots.count)

    def with_overrides(self, **dotted: Any) -> Scenario:
        """A copy with dotted keys replaced, e.g. ``{"avoidance.method": "none"}``; validated."""
        data = self.model_dump()
        for key, value in dotted.items():
            node = data
            parts = key.split(".")
            for part in parts[:-1]:
                node = node[part]
            node[parts[-1]] = value
        return from_dict(data, source="<overrides>")


def _key_path(loc: tuple[Any, ...]) -> str:
    parts: list[str] = []
    for item in loc:
        if isinstance(item, int):
            parts[-1:] = [f"{parts[-1]}[{item}]"] if parts else [f"[{item}]"]
        else:
            parts.append(str(item))
    return ".".join(parts)


def _known_keys(loc: tuple[Any, ...]) -> list[str]:
    model: Any = Scenario
    for item in loc[:-1]:
        if isinstance(item, int):
            continue
        field = model.model_fields.get(item)
        if field is None:
            return []
        ann = field.annotation
        model = _model_in(ann)
        if model is None:
            return []
    return list(model.model_fields)


def _model_in(annotation: Any) -> Any:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in getattr(annotation, "__args__", ()) or ():
        found = _model_in(arg)
        if found is not None:
            return found
    return None


def _first_error(exc: ValidationError) -> tuple[str, str]:
    err = exc.errors()[0]
    loc = tuple(x for x in err["loc"] if not (isinstance(x, str) and x.startswith("function-")))
    key = _key_path(loc) or "(top level)"
    if err["type"] == "extra_forbidden":
        name = str(loc[-1])
        close = difflib.get_close_matches(name, _known_keys(loc), n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        return key, f"unknown key{hint}"
    msg = err["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    return key, msg


def from_dict(data: Any, source: str = "<dict>", name: str | None = None) -> Scenario:
    """Validate a scenario document; raise ScenarioError naming the source and key."""
    if not isinstance(data, dict):
        raise ScenarioError(source, "a scenario must be a mapping of keys to values")
    if "name" not in data or not data.get("name"):
        data = {**data, "name": name or Path(source).stem}
    try:
        scenario = Scenario.model_validate(data)
    except ValidationError as exc:
        key, msg = _first_error(exc)
        raise ScenarioError(source, msg, key) from None
    _check_physics(scenario, source)
    _check_orca(scenario, source)
    _check_obstacles(scenario, source)
    _check_explicit_robots(scenario, source)
    _check_events(scenario, source)
    _check_formation(scenario, source)
    return scenario


def load(path: str | Path) -> Scenario:
    """Read and validate a scenario YAML file."""
    path = Path(path)
    source = str(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise ScenarioError(source, "no such file") from None
    except OSError as exc:
        raise ScenarioError(source, f"cannot read: {exc.strerror}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark is not None else ""
        problem = getattr(exc, "problem", None) or "invalid YAML"
        raise ScenarioError(source, f"YAML syntax error: {where}{problem}") from None
    return from_dict(data, source=source, name=path.stem)


def _check_physics(s: Scenario, source: str) -> None:
    """One physics substep must not carry a disc through another (tunnelling)."""
    r = s.robots
    per_substep = r.speed / s.physics.substeps
    if per_substep > SUBSTEP_FRACTION * r.radius:
        need = math.ceil(r.speed / (SUBSTEP_FRACTION * r.radius))
        raise ScenarioError(
            source,
            f"robots.speed / physics.substeps = {per_substep:g} moves a disc more than "
            f"{SUBSTEP_FRACTION:g} x robots.radius per substep; discs could pass through "
            f"each other (use physics.substeps >= {need})",
            "physics.substeps",
        )


def _check_orca(s: Scenario, source: str) -> None:
    """ORCA may only count the discs a robot senses. Only a run of ORCA is held to it: a
    file for follow-the-gap with a short sensing range was refused over a default it does
    not use (``with_overrides`` checks again when a run switches to ORCA)."""
    o = s.avoidance.orca
    if s.avoidance.method == "orca" and o.neighbor_dist > s.robots.sense_range:
        raise ScenarioError(
            source,
            f"{o.neighbor_dist:g} is beyond robots.sense_range ({s.robots.sense_range:g}): "
            "a robot cannot avoid discs it does not sense",
            "avoidance.orca.neighbor_dist",
        )


def _check_obstacles(s: Scenario, source: str) -> None:
    """Polygons are simple and convex (pymunk takes a polygon's convex hull), every
    obstacle overlaps the world, and enough free space is left for the robots."""
    from shapely.geometry import Point, Polygon, box
    from shapely.validation import explain_validity

    w, h = s.world.size
    inside = box(0.0, 0.0, w, h)
    for i, ob in enumerate(s.obstacles):
        key = f"obstacles[{i}]"
        if ob.polygon is not None:
            poly = Polygon(ob.polygon)
            if not poly.is_valid:
                why = explain_validity(poly)
                raise ScenarioError(source, f"invalid polygon: {why}", f"{key}.polygon")
            if poly.area <= 0:
                raise ScenarioError(source, "polygon has no area", f"{key}.polygon")
            if poly.convex_hull.area > poly.area * (1 + 1e-9) + 1e-12:
                raise ScenarioError(
                    source,
                    "polygon is not convex; build a concave shape from convex pieces",
                    f"{key}.polygon",
                )
            shape = poly
        else:
            shape = Point(ob.circle.center).buffer(ob.circle.radius, 64)
        if not shape.intersects(inside):
            raise ScenarioError(source, "obstacle lies outside the world", key)
    if s.obstacles:
        from shapely.ops import unary_union

        blocked = unary_union(
            [
                Polygon(ob.polygon)
                if ob.polygon is not None
                else Point(ob.circle.center).buffer(ob.circle.radius, 64)
                for ob in s.obstacles
            ]
        ).intersection(inside)
        free = inside.area - blocked.area
        need = 2 * s.n * math.pi * s.robots.radius**2
        if free < need:
            raise ScenarioError(
                source,
                f"obstacles leave {free:.1f} of free area; {s.n} robots need at least {need:.1f}",
                "obstacles",
            )


def _check_explicit_robots(s: Scenario, source: str) -> None:
    r = s.robots
    w, h = s.world.size
    if min(w, h) <= 2 * (r.radius + s.avoidance.margin):
        raise ScenarioError(
            source,
            f"world {w:g}x{h:g} is too narrow for a disc of radius {r.radius:g}",
            "world.size",
        )
    if r.list is None:
        area_needed = s.n * math.pi * r.radius**2
        if area_needed > 0.5 * w * h:
            raise ScenarioError(
                source, f"world {w}x{h} is too small for {s.n} robots", "world.size"
            )
        return
    seen: set[int] = set()
    for i, robot in enumerate(r.list):
        key = f"robots.list[{i}]"
        if robot.id in seen:
            raise ScenarioError(source, f"duplicate id {robot.id}", f"{key}.id")
        seen.add(robot.id)
        x, y = robot.position
        if not (r.radius <= x <= w - r.radius and r.radius <= y <= h - r.radius):
            raise ScenarioError(source, "robot touches or is outside the wall", f"{key}.position")
    pts = [rb.position for rb in r.list]
    for i in range(len(pts)):
        for j in range(i):
            if math.dist(pts[i], pts[j]) < 2 * r.radius:
                raise ScenarioError(
                    source,
                    f"robot {r.list[i].id} overlaps robot {r.list[j].id}",
                    f"robots.list[{i}].position",
                )


def _check_events(s: Scenario, source: str) -> None:
    """Removed ids must exist by then, added ids must be new and inside the world."""
    r = s.robots
    w, h = s.world.size
    alive = {rb.id for rb in r.list} if r.list is not None else set(range(int(r.count or 0)))
    ever = set(alive)
    order = sorted(range(len(s.events)), key=lambda i: s.events[i].round)
    for i in order:
        ev = s.events[i]
        for rid in ev.remove:
            if rid not in alive:
                raise ScenarioError(
                    source, f"no robot {rid} is alive at round {ev.round}", f"events[{i}].remove"
                )
            alive.discard(rid)
        for rank in ev.remove_rank:
            if not -len(alive) <= rank < len(alive):
                raise ScenarioError(
                    source,
                    f"rank {rank} is out of range for {len(alive)} robots",
                    f"events[{i}].remove_rank",
                )
        for _ in ev.remove_rank:
            alive.pop()  # which one is known only at run time; only the count matters here
        for j, spec in enumerate(ev.add):
            key = f"events[{i}].add[{j}]"
            if spec.id in ever:
                raise ScenarioError(source, f"id {spec.id} is already taken", f"{key}.id")
            if spec.beside_rank is not None:
                if not -len(alive) <= spec.beside_rank < len(alive):
                    raise ScenarioError(
                        source,
                        f"rank {spec.beside_rank} is out of range for {len(alive)} robots",
                        f"{key}.beside_rank",
                    )
                alive.add(spec.id)
                ever.add(spec.id)
                continue
            x, y = spec.position
            if not (r.radius <= x <= w - r.radius and r.radius <= y <= h - r.radius):
                raise ScenarioError(
                    source, "robot touches or is outside the wall", f"{key}.position"
                )
            if not math.isfinite(spec.value):
                raise ScenarioError(source, "value must be a finite number", f"{key}.value")
            alive.add(spec.id)
            ever.add(spec.id)


def _check_formation(s: Scenario, source: str) -> None:
    """A shape needs the slots rule, room between neighbours for two discs and the margin,
    neighbours within radio reach, and a world it fits in at some orientation."""
    f = s.formation
    if not s.shaped:
        if f.spacing is not None:
            raise ScenarioError(
                source,
                "the line's spacing is set by its two ends; spacing is for ring, square and spiral",
                "formation.spacing",
            )
        return
    if s.sorting.rule != "slots":
        raise ScenarioError(
            source,
            f"a {f.shape} needs sorting.rule: slots (the paper's rule forms only the line)",
            "formation.shape",
        )
    r = s.robots
    touch = 2 * r.radius + s.avoidance.margin
    # the closest two slots of a shape are a little nearer than the spacing (shapes.py)
    near = s.spacing * closest_slot_factor(f.shape, s.n)
    if near < touch - 1e-9:
        raise ScenarioError(
            source,
            f"{s.spacing:g} brings two slots of the {f.shape} within {near:.3g} of each other, "
            f"below 2 * robots.radius + avoidance.margin = {touch:g}",
            "formation.spacing",
        )
    reach = r.comm_range - r.speed - 0.5  # the safe link of controllers/params.py
    if s.spacing > reach:
        raise ScenarioError(
            source,
            f"{s.spacing:g} is beyond the longest tree edge a robot keeps ({reach:g}, "
            "robots.comm_range - robots.speed - 0.5): neighbours on the shape could not "
            "stay in touch",
            "formation.spacing",
        )
    w, h = s.world.size
    span = shape_span(f.shape, s.n, s.spacing * loose(f.shape))
    room = 2 * (r.radius + s.avoidance.margin)
    if not any(sw + room <= w and sh + room <= h for sw, sh in span):
        sw, sh = min(span, key=lambda wh: max(wh[0] - w, wh[1] - h))
        raise ScenarioError(
            source,
            f"a {f.shape} of {s.n} robots at spacing {s.spacing:g} spans {sw:.1f} x {sh:.1f}"
            f"{' while the sort inserts robots' if loose(f.shape) != 1 else ''}; "
            f"it does not fit in the world ({w:g} x {h:g}) at any orientation",
            "formation",
        )


def closest_slot_factor(shape: str, n: int) -> float:
    """The smallest distance between two slots of the shape, in spacings."""
    pts = slot_points(shape, min(n, 64), 1.0)
    d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
    d[np.diag_indices(len(pts))] = np.inf
    return float(d.min())


def shape_span(shape: str, n: int, spacing: float) -> list[tuple[float, float]]:
    """Width and height of the shape's slots, turned every 5 degrees."""
    pts = slot_points(shape, n, spacing)
    out = []
    for deg in range(0, 180, 5):
        q = rotate(pts, math.radians(deg))
        ext = q.max(axis=0) - q.min(axis=0)
        out.append((float(ext[0]), float(ext[1])))
    return out
