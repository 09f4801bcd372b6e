"""The bone-length solver: synthesised joints moved as little as it takes to give every bone its length, given
joints never moving (`hold_bone_lengths`), and, on a skeleton a BVH is written on, a pose of that rigid skeleton
wherever the given joints allow it (issue #15). The synthesiser runs it on every sample.

On the data's path after the skeleton and the geometry (its rigid fits are `geometry.kabsch`), before the
representation."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from motionsynth.geometry import kabsch, rotvec_matrices
from motionsynth.skeleton import topological_order


# --------------------------------------------------------------------------------------------- bone lengths
def bone_lengths_of(positions: np.ndarray, mask: np.ndarray, parents: Sequence[int],
                    rest: np.ndarray) -> np.ndarray:
    """(J,) the length of the bone ending at each joint: its median over the frames where both ends are given,
    else the ``rest`` length (the skeleton's). ``positions`` (T, J, 3), ``mask`` (T, J); the root's entry is 0."""
    lengths = np.asarray(rest, np.float64).copy()
    for j, p in enumerate(parents):
        if p < 0:
            lengths[j] = 0.0
            continue
        both = mask[:, j] & mask[:, p]
        if both.any():
            lengths[j] = float(np.median(np.linalg.norm(positions[both, j] - positions[both, p], axis=-1)))
    return lengths


def hold_bone_lengths(positions: np.ndarray, mask: np.ndarray, parents: Sequence[int], lengths: np.ndarray,
                      rounds: int = 20, offsets: np.ndarray | None = None, polish: int = 4) -> np.ndarray:
    """Synthesised joints moved as little as it takes to give every bone its length; given joints never move.

    Position-based projection: each round visits every bone (parents first) and moves its synthesised end(s)
    along the bone until it has its length, splitting the move when both ends are synthesised (so a bone from a
    synthesised parent to a given child is fixed by moving the parent). On a tree this converges in a few rounds
    wherever the given joints leave room. Always ``rounds`` rounds, so that an item's result does not depend on
    the others in its batch. ``positions`` (..., T, J, 3), ``mask`` (..., T, J) or (T, J) True = given,
    ``lengths`` (J,) or, one set per leading item, (B, J) for positions (B, ..., T, J, 3); returns float32
    positions of the same shape.

    The visits run in `bone_waves`: bones that share no joint, visited at once, with the result of visiting
    them one by one.

    With ``offsets`` (the (J, 3) rest offsets of the skeleton a BVH of the result is written on) the result is a
    pose of that rigid skeleton wherever the given joints allow it, so that a file with rotations only below the
    root reproduces it (`formats.bvh.write_bvh_report`, issue #15):

    - a joint's children with a bone (two or more: Bandai-Namco's hips with the spine and both legs) keep their
      rest arrangement, the rest offsets' directions at their lengths turned as one (`geometry.kabsch`), since a
      BVH joint has one rotation for all of them;
    - ``polish`` rounds on the frames where a given joint hangs from a synthesised one then solve each synthesised
      joint against its neighbours in the tree (`_polish`; the joints a zero-length bone joins, CMU's ``*_dup``,
      count as one): a joint between two given ones goes to the nearest point of the circle its two bones
      allow, where the bone-by-bone projection crawls (a nearly straight elbow or finger chain);
    - a last pass down the tree (`_place_down`) sets every synthesised joint from its parent: on the line to
      where it was, at its length exactly, a set of children turned rigidly onto where they were (given
      children weighing most). The bones of synthesised joints then have their
      lengths exactly; what the given joints leave (a bone from a synthesised joint to a given one, given
      children out of the rest arrangement) stays, and the BVH writer reports it.
    """
    out = np.array(positions, np.float32, copy=True, order="C")  # frames below must be a view of it
    J = out.shape[-2]
    free = ~np.broadcast_to(mask, out.shape[:-1])
    lengths = np.asarray(lengths, np.float32)
    lengths = np.broadcast_to(lengths.reshape(lengths.shape[:-1] + (1,) * (out.ndim - 1 - lengths.ndim) + (J,)),
                              out.shape[:-1])
    frames = out.reshape(-1, J, 3)
    free, lengths = free.reshape(-1, J), lengths.reshape(-1, J)
    rows = np.flatnonzero(free.any(axis=1))  # every frame is its own problem; frames with nothing free stay
    if not len(rows):
        return out
    x = np.ascontiguousarray(frames[rows].transpose(1, 2, 0))  # (J, 3, N): a contiguous run per coordinate
    free, lengths = free[rows].T, lengths[rows].T  # (J, N)
    bones = [(j, parents[j]) for j in topological_order(parents) if parents[j] >= 0]
    bones = [(j, p) for j, p in bones if (free[j] | free[p]).any()]
    if not bones:
        return out
    child, parent = np.array(bones).T
    ends_j, ends_p = free[child].astype(np.float32), free[parent].astype(np.float32)  # (bones, N)
    share = np.maximum(ends_j + ends_p, 1.0)
    # the part of a bone's correction each end takes: half each when both are synthesised, none when given
    take_j, take_p, length = ends_j / share, ends_p / share, lengths[child]
    for wave in bone_waves(tuple(bones), rounds):
        j, p = child[wave], parent[wave]
        xj, xp = x[j], x[p]
        bone = xj - xp  # (n, 3, N)
        norm = np.sqrt(np.einsum("bcn,bcn->bn", bone, bone))
        # a zero-length synthesised bone has no direction to stretch along: it is left as it is
        stretch = np.where(norm > 1e-9, 1.0 - length[wave] / np.maximum(norm, 1e-9), 0.0)
        x[j] = xj - bone * (stretch * take_j[wave])[:, None]
        x[p] = xp + bone * (stretch * take_p[wave])[:, None]
    if offsets is not None:
        x = _hold_rigid(x, free, lengths, tuple(int(p) for p in parents), np.asarray(offsets, np.float64), polish)
    frames[rows] = x.transpose(2, 0, 1)
    return out


@functools.lru_cache(maxsize=64)  # one schedule per skeleton and mask pattern, asked for on every request
def bone_waves(bones: tuple[tuple[int, int], ...], rounds: int) -> tuple[np.ndarray, ...]:
    """``rounds`` passes over ``bones`` (in order) regrouped into waves: each wave a set of bone indices that share
    no joint, every visit placed after the visits before it that touch one of its joints. Running the waves in
    order gives the result of the visits one by one (38 bones x 20 rounds: 740 visits in 90 waves)."""
    done_at: dict[int, int] = {}  # joint -> the wave of the last visit that touched it
    waves: list[list[int]] = []
    for _ in range(rounds):
        for b, (j, p) in enumerate(bones):
            w = max(done_at.get(j, -1), done_at.get(p, -1)) + 1
            if w == len(waves):
                waves.append([])
            waves[w].append(b)
            done_at[j] = done_at[p] = w
    return tuple(np.array(w) for w in waves)


# ------------------------------------------------------------------------------ a rigid skeleton's pose (BVH-exact)
_ZERO = 1e-9  # metres: a bone this short joins two joints into one point (CMU's `*_dup` joints)
_GIVEN_WEIGHT = 1e4  # how much more a given joint weighs than a synthesised one in a rigid fit
_TOLERANCE = 1e-5  # metres: a frame whose joints miss their bones by more gets (more) rounds of `_polish`
_MAX_ROUNDS = 64  # at most this many
_DAMPING = 1e-3  # of the Gauss-Newton steps, per bone: a direction that the bones hardly hold moves little
_MAX_STEP = 0.02  # metres (and radians): the largest Gauss-Newton step, so that a poorly held block cannot fly off


@dataclass(frozen=True)
class _RigidPlan:
    """The structure `_hold_rigid` works on, worked out once per skeleton (and set of zero-length bones)."""

    levels: tuple[np.ndarray, ...]  # joints by depth (depth >= 1), for the pass down the tree
    clusters: tuple[tuple[int, np.ndarray, np.ndarray], ...]  # (parent, children with a bone, their unit rest dirs)
    in_cluster: np.ndarray  # (J,) bool: the joint is one of a cluster's children
    node_of: np.ndarray  # (J,) the node (index into `reps`) each joint belongs to
    reps: np.ndarray  # (n,) the top joint of each node; a node is a joint and the joints zero-length bones join it to
    members: tuple[tuple[int, int], ...]  # (node, joint) for every joint that is not its node's top
    waves: tuple[tuple[tuple[np.ndarray, np.ndarray, np.ndarray], ...], ...]  # per wave, per degree: nodes,
    # (k, deg) neighbour nodes, (k, deg) the joint whose bone length each neighbour is at
    edges: np.ndarray  # (e, 3): node, its parent's node, the joint of the bone between them
    blocks: tuple[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray], ...]  # per cluster: its nodes (its
    # parent's first), and per bone that leaves it: the member it leaves from, the node it goes to, its joint


@functools.lru_cache(maxsize=64)
def _rigid_plan(parents: tuple[int, ...], directions: tuple[tuple[float, float, float], ...],
                zero: tuple[bool, ...]) -> _RigidPlan:
    J = len(parents)
    order = topological_order(parents)
    depth = np.zeros(J, int)
    for j in order:
        depth[j] = depth[parents[j]] + 1 if parents[j] >= 0 else 0
    levels = tuple(np.array([j for j in order if depth[j] == d]) for d in range(1, depth.max() + 1))
    dirs = np.asarray(directions, np.float64)
    norm = np.linalg.norm(dirs, axis=1)
    children = [[c for c in range(J) if parents[c] == p] for p in range(J)]
    clusters, in_cluster = [], np.zeros(J, bool)
    for p in order:
        kids = [c for c in children[p] if not zero[c] and norm[c] > _ZERO]
        if len(kids) >= 2:
            clusters.append((p, np.array(kids), dirs[kids] / norm[kids, None]))
            in_cluster[kids] = True
    top = np.arange(J)
    for j in order:  # a zero-length bone joins a joint to its parent's node
        if parents[j] >= 0 and zero[j]:
            top[j] = top[parents[j]]
    reps = np.array([j for j in order if top[j] == j])
    index = {int(r): n for n, r in enumerate(reps)}
    node_of = np.array([index[int(top[j])] for j in range(J)])
    members = tuple((int(node_of[j]), j) for j in order if top[j] != j)
    # the node tree: each node's neighbours (its parent's node, its children's nodes) and the bone to each
    nbrs: list[list[tuple[int, int]]] = [[] for _ in reps]
    ndepth = np.zeros(len(reps), int)
    for n, r in enumerate(reps):
        if parents[r] >= 0:
            q = int(node_of[parents[r]])
            nbrs[n].append((q, int(r)))
            nbrs[q].append((n, int(r)))
            ndepth[n] = ndepth[q] + 1
    blocks, in_block = [], set()
    for p, kids, _ in clusters:  # a cluster moves as one rigid block, held by the bones that leave it
        ids = [int(node_of[p])] + [int(node_of[c]) for c in kids]
        ext = [(i, q, b) for i, n in enumerate(ids) for q, b in nbrs[n] if q not in ids]
        blocks.append((np.array(ids), np.array([e[0] for e in ext], int), np.array([e[1] for e in ext], int),
                       np.array([e[2] for e in ext], int)))
        in_block.update(ids)
    waves = []
    for parity in (0, 1):  # a tree's nodes of even depth share no bone, nor do those of odd depth
        groups = []
        nodes = [n for n in range(len(reps)) if ndepth[n] % 2 == parity and nbrs[n] and n not in in_block]
        for deg in sorted({len(nbrs[n]) for n in nodes}):
            sel = [n for n in nodes if len(nbrs[n]) == deg]
            groups.append((np.array(sel), np.array([[v[0] for v in nbrs[n]] for n in sel]),
                           np.array([[v[1] for v in nbrs[n]] for n in sel])))
        waves.append(tuple(groups))
    edges = np.array([(n, int(node_of[parents[r]]), int(r)) for n, r in enumerate(reps) if parents[r] >= 0],
                     int).reshape(-1, 3)
    return _RigidPlan(levels, tuple(clusters), in_cluster, node_of, reps, members, tuple(waves), edges,
                      tuple(blocks))


def _hold_rigid(x: np.ndarray, free: np.ndarray, lengths: np.ndarray, parents: tuple[int, ...],
                offsets: np.ndarray, polish: int) -> np.ndarray:
    """`hold_bone_lengths`'s rigid finish (its docstring) on (J, 3, N) positions, (J, N) free joints and lengths."""
    zero = tuple(bool(z) for z in (lengths <= _ZERO).all(axis=1))
    plan = _rigid_plan(parents, tuple(tuple(float(v) for v in o) for o in offsets), zero)
    # the frames where a given joint hangs from a synthesised one: the pass down the tree cannot reach it there
    P = np.array([max(p, 0) for p in parents])
    mixed = np.flatnonzero((~free & free[P]).any(axis=0))
    if polish > 0 and len(mixed):
        x[:, :, mixed] = _polish(x[:, :, mixed].astype(np.float64), free[:, mixed],
                                 lengths[:, mixed].astype(np.float64), plan, polish)
    return _place_down(x, free, lengths, parents, plan)


def _polish(x: np.ndarray, free: np.ndarray, lengths: np.ndarray, plan: _RigidPlan, rounds: int) -> np.ndarray:
    """Block Gauss-Seidel on the node tree (`_rigid_plan`): each synthesised node moved to where its bones to its
    neighbours have their lengths (one bone: along it; two: the nearest point of the circle they allow; more: a
    few damped Gauss-Newton steps), each cluster moved as one rigid block (`_move_block`)."""
    X = x[plan.reps].copy()  # (n, 3, N)
    given = ~free[plan.reps]
    for n, j in plan.members:  # a node is given where any of its joints is: there it is that joint
        take = ~free[j] & ~given[n]
        X[n] = np.where(take, x[j], X[n])
        given[n] |= ~free[j]
    blocks = []  # each cluster's rest arrangement fitted onto where its nodes are (given ones weighing most)
    for (_, kids, dirs), (ids, *bones) in zip(plan.clusters, plan.blocks):
        rest = np.concatenate([np.zeros((1, 3, X.shape[-1])), dirs[:, :, None] * lengths[kids][:, None]])
        w = np.where(given[ids], _GIVEN_WEIGHT, 1.0)  # (m, N)
        mean_x = (w[:, None] * X[ids]).sum(0) / w.sum(0)
        mean_q = (w[:, None] * rest).sum(0) / w.sum(0)
        R = kabsch((rest - mean_q).transpose(2, 0, 1), (X[ids] - mean_x).transpose(2, 0, 1), w.T)
        blocks.append([ids, w, np.einsum("nij,mjn->min", R, rest - mean_q) + mean_x, bones])
    # Rounds in chunks, on the frames still above the tolerance and still improving (most frames need none:
    # the bone-by-bone projection has left them there; a nearly straight chain between two given joints far
    # apart can stall short of it, and the writer then reports what is left): each frame's result depends on
    # that frame alone.
    worst = _violation(X, given, lengths, blocks, plan)
    last = np.full_like(worst, np.inf)
    for _ in range(max(1, _MAX_ROUNDS // rounds) if rounds else 0):
        left = np.flatnonzero((worst > _TOLERANCE) & (worst < 0.9 * last))
        if not len(left):
            break
        last[left] = worst[left]
        Xs = X[:, :, left]
        part = [[ids, w[:, left], P[:, :, left], bones] for ids, w, P, bones in blocks]
        _polish_rounds(Xs, given[:, left], lengths[:, left], part, plan, rounds)
        X[:, :, left] = Xs
        for block, sub in zip(blocks, part):
            block[2][:, :, left] = sub[2]
        worst[left] = _violation(Xs, given[:, left], lengths[:, left], part, plan)
    for j in range(len(x)):
        x[j] = np.where(free[j], X[plan.node_of[j]], x[j])
    return x


def _polish_rounds(X: np.ndarray, given: np.ndarray, lengths: np.ndarray, blocks: list, plan: _RigidPlan,
                   rounds: int) -> None:
    """``rounds`` rounds of `_polish`, in place on the (n, 3, N) nodes ``X`` and the blocks' positions."""
    for _ in range(rounds):
        for wave in plan.waves:
            for nodes, nb, bone in wave:
                X[nodes] = np.where(given[nodes][:, None], X[nodes], _solve_nodes(X[nodes], X[nb], lengths[bone]))
        for block in blocks:
            ids, w, P, bones = block
            block[2] = P = _move_block(P, X, ids, given[ids], w, lengths, *bones)
            X[ids] = np.where(given[ids][:, None], X[ids], P)


def _violation(X: np.ndarray, given: np.ndarray, lengths: np.ndarray, blocks: list, plan: _RigidPlan) -> np.ndarray:
    """(N,) the largest error of a frame's nodes: a bone's length, a block's distance from its given members."""
    worst = np.zeros(X.shape[-1])
    if len(plan.edges):
        a, b, bone = plan.edges.T
        d = X[a] - X[b]
        worst = np.abs(np.sqrt(np.einsum("ecn,ecn->en", d, d)) - lengths[bone]).max(axis=0)
    for ids, _, P, _ in blocks:  # (a block's free nodes are where it is after its first round)
        worst = np.maximum(worst, np.sqrt(((P - X[ids]) ** 2).sum(axis=1)).max(axis=0))
    return worst


def _move_block(P: np.ndarray, X: np.ndarray, ids: np.ndarray, given: np.ndarray, w: np.ndarray,
                lengths: np.ndarray, leaves: np.ndarray, to: np.ndarray, bone: np.ndarray) -> np.ndarray:
    """A rigid block's (m, 3, N) node positions ``P`` after one damped Gauss-Newton step on its six degrees of
    freedom: the bones that leave it, from member ``leaves`` to node ``to`` of ``X`` (joint ``bone``), towards their
    lengths, its given members (``given`` (m, N)) towards where they are."""
    N = P.shape[-1]
    c = (w[:, None] * P).sum(0) / w.sum(0)
    arm = P - c
    rows, res = [], []
    if len(leaves):  # a bone that leaves the block: d |p - y| = u . (dt + dw x (p - c))
        d = P[leaves] - X[to]
        dist = np.sqrt(np.einsum("ecn,ecn->en", d, d))
        u = d / np.maximum(dist, _ZERO)[:, None]
        rows.append(np.concatenate([u, np.cross(arm[leaves], u, axis=1)], axis=1))  # (e, 6, N)
        res.append(np.where(dist > _ZERO, dist - lengths[bone], 0.0))  # (e, N)
    # a given member stays where it is: d p = dt - (p - c) x dw, three rows each, weighted
    on = np.where(given, np.sqrt(w), 0.0)[:, None]  # (m, 1, N)
    a0, a1, a2 = arm[:, 0] * on[:, 0], arm[:, 1] * on[:, 0], arm[:, 2] * on[:, 0]
    z, o = np.zeros_like(a0), on[:, 0]
    rows += [np.stack([o, z, z, z, a2, -a1], 1), np.stack([z, o, z, -a2, z, a0], 1), np.stack([z, z, o, a1, -a0, z], 1)]
    off = (P - X[ids]) * on
    res += [off[:, 0], off[:, 1], off[:, 2]]
    Jt = np.concatenate(rows).transpose(2, 0, 1)  # (N, rows, 6)
    r = np.concatenate(res).T[..., None]  # (N, rows, 1)
    A = Jt.transpose(0, 2, 1) @ Jt + _DAMPING * max(len(leaves), 1) * np.eye(6)  # what nothing holds stays put
    step = -np.linalg.solve(A, Jt.transpose(0, 2, 1) @ r)[..., 0]  # (N, 6)
    step *= np.minimum(1.0, _MAX_STEP / np.maximum(np.abs(step).max(axis=1), 1e-12))[:, None]
    turn = rotvec_matrices(step[:, 3:])  # (N, 3, 3)
    trial = np.einsum("nij,mjn->min", turn, arm) + c + step[:, :3].T

    def cost(Q: np.ndarray) -> np.ndarray:  # (N,) what the step minimises
        out = (w * np.where(given, ((Q - X[ids]) ** 2).sum(axis=1), 0.0)).sum(axis=0)
        if len(leaves):
            d = Q[leaves] - X[to]
            out = out + ((np.sqrt(np.einsum("ecn,ecn->en", d, d)) - lengths[bone]) ** 2).sum(axis=0)
        return out

    return np.where((cost(trial) < cost(P))[None, None], trial, P)  # a step is kept only where it helps


def _solve_nodes(x: np.ndarray, y: np.ndarray, L: np.ndarray) -> np.ndarray:
    """(k, 3, N) points moved to distances (k, d, N) ``L`` from their (k, d, 3, N) neighbours ``y``."""
    d = x[:, None] - y  # (k, d, 3, N)
    dist = np.sqrt(np.einsum("kdcn,kdcn->kdn", d, d))
    if y.shape[1] == 1:  # along the one bone
        scale = np.where(dist > _ZERO, L / np.maximum(dist, _ZERO), 1.0)
        return y[:, 0] + d[:, 0] * scale[:, 0, None]
    if y.shape[1] == 2:  # the circle where the two spheres meet, its point nearest to x
        a, b, La, Lb = y[:, 0], y[:, 1], L[:, 0], L[:, 1]
        e = b - a
        gap = np.sqrt(np.einsum("kcn,kcn->kn", e, e))
        u = e / np.maximum(gap, _ZERO)[:, None]
        # where the spheres miss each other (the chain stretched too far, or folded: one sphere inside the other,
        # the two neighbours closer than the bones' difference) the point on the axis that splits the misfit
        stretched, folded = gap >= La + Lb, gap <= np.abs(La - Lb)
        h = np.select([stretched, folded & (La > Lb), folded],
                      [0.5 * (La + gap - Lb), 0.5 * (La + gap + Lb), -0.5 * (La + Lb - gap)],
                      (gap * gap + La * La - Lb * Lb) / (2 * np.maximum(gap, _ZERO)))
        rho = np.where(folded, 0.0, np.sqrt(np.maximum(La * La - h * h, 0.0)))  # (on the axis where they miss)
        centre = a + u * h[:, None]
        v = x - centre
        v = v - u * np.einsum("kcn,kcn->kn", v, u)[:, None]
        nv = np.sqrt(np.einsum("kcn,kcn->kn", v, v))
        on_circle = centre + v * (rho / np.maximum(nv, _ZERO))[:, None]
        ok = (gap > _ZERO) & (nv > _ZERO)
        # a degenerate case (the two neighbours at one point, or x on their axis): along the first bone
        along = a + d[:, 0] * np.where(dist[:, 0] > _ZERO, La / np.maximum(dist[:, 0], _ZERO), 1.0)[:, None]
        on_axis = (gap > _ZERO)[:, None] & (rho < _ZERO)[:, None]
        return np.where(ok[:, None], on_circle, np.where(on_axis, centre, along))
    def cost(x):
        d = x[:, None] - y
        return ((np.sqrt(np.einsum("kdcn,kdcn->kdn", d, d)) - L) ** 2).sum(axis=1)  # (k, N)

    now = cost(x)
    for _ in range(2):  # three or more bones: damped Gauss-Newton on sum (|x - y| - L)^2, a step kept if it helps
        d = x[:, None] - y
        dist = np.sqrt(np.einsum("kdcn,kdcn->kdn", d, d))
        u = d / np.maximum(dist, _ZERO)[:, :, None]
        r = np.where(dist > _ZERO, dist - L, 0.0)
        A = np.einsum("kdin,kdjn->ijkn", u, u) + (_DAMPING * y.shape[1] * np.eye(3))[:, :, None, None]
        step = _solve3(A, np.einsum("kdin,kdn->ikn", u, r)).transpose(1, 0, 2)  # (k, 3, N)
        step *= np.minimum(1.0, _MAX_STEP / np.maximum(np.abs(step).max(axis=1), 1e-12))[:, None]
        trial = x - step
        after = cost(trial)
        better = after < now
        x, now = np.where(better[:, None], trial, x), np.where(better, after, now)
    return x


def _solve3(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(3, ...) solutions of symmetric positive definite (3, 3, ...) systems, by cofactors (no LAPACK call per
    tiny matrix)."""
    c00 = A[1, 1] * A[2, 2] - A[1, 2] * A[2, 1]
    c01 = A[1, 2] * A[2, 0] - A[1, 0] * A[2, 2]
    c02 = A[1, 0] * A[2, 1] - A[1, 1] * A[2, 0]
    c11 = A[0, 0] * A[2, 2] - A[0, 2] * A[2, 0]
    c12 = A[0, 1] * A[2, 0] - A[0, 0] * A[2, 1]
    c22 = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
    det = A[0, 0] * c00 + A[0, 1] * c01 + A[0, 2] * c02
    inv = 1.0 / np.where(np.abs(det) > 1e-300, det, 1e-300)
    return np.stack([(c00 * b[0] + c01 * b[1] + c02 * b[2]) * inv,
                     (c01 * b[0] + c11 * b[1] + c12 * b[2]) * inv,
                     (c02 * b[0] + c12 * b[1] + c22 * b[2]) * inv])


def _place_down(x: np.ndarray, free: np.ndarray, lengths: np.ndarray, parents: tuple[int, ...],
                plan: _RigidPlan) -> np.ndarray:
    """Every synthesised joint set from its (already set) parent, depth by depth: on the line from its parent to
    where it was, at its bone's length exactly; a cluster's synthesised children where the cluster's rest
    arrangement, turned about the parent onto where they were (given ones weighing most), puts them. A joint
    below keeps its place as far as its own bone allows (the subtree is not dragged along, so a synthesised
    foot stays where the decoder put it)."""
    by_parent = {p: (kids, dirs) for p, kids, dirs in plan.clusters}
    P = np.asarray(parents)
    for level in plan.levels:
        single = level[~plan.in_cluster[level]]
        if len(single):
            p = P[single]
            bone = x[single] - x[p]  # from the parent as set, to where the joint was
            norm = np.sqrt(np.einsum("jcn,jcn->jn", bone, bone))
            placed = x[p] + bone * np.where(norm > _ZERO, lengths[single] / np.maximum(norm, _ZERO), 1.0)[:, None]
            x[single] = np.where(free[single][:, None], placed, x[single])
        for p in np.unique(P[level[plan.in_cluster[level]]]):
            kids, dirs = by_parent[int(p)]
            rest = dirs[:, :, None] * lengths[kids][:, None]  # (k, 3, N)
            seen = x[kids] - x[p]
            R = kabsch(rest.transpose(2, 0, 1), seen.transpose(2, 0, 1), np.where(free[kids], 1.0, _GIVEN_WEIGHT).T)
            placed = x[p] + np.einsum("nij,kjn->kin", R, rest)
            x[kids] = np.where(free[kids][:, None], placed, x[kids])
    return x
