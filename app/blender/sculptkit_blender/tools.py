"""Bandage, Relax and Transfer on Blender objects: read the shapes, solve with sculptkit, and
return the results; nothing is written here, so a failure leaves every key as it was."""
from . import engine


def addon_module_path(context):
    prefs = context.preferences.addons.get(__package__)
    return prefs.preferences.module_path if prefs else ""


def active_key(obj):
    """The object's active shape key; ValueError when it has none."""
    if obj is None or obj.type != 'MESH':
        raise ValueError("the active object is not a mesh")
    key = obj.active_shape_key
    if key is None:
        raise ValueError(f"{obj.name}: has no shape keys (add a Basis and a key to edit)")
    return key


def solve(sk, obj, settings, tool, shape, weights):
    """Inputs: tool 'BANDAGE' or 'RELAX', shape (n, 3), weights (n,). Output: (result, note)."""
    solvers = engine.solvers_for(sk, obj)
    if tool == 'BANDAGE':
        bandage = solvers.bandage_solver(sk, settings.power, settings.laplacian.lower(),
                                         settings.keep_volume)
        result = bandage.solve(shape, weights)
        stats = bandage.last_stats
        note = stats.message or f"{stats.update}, {stats.free_vertices} free, {stats.total_ms:.1f} ms"
        return result, note
    relax = solvers.relax_solver(sk)
    result = relax.relax(shape, weights, iterations=settings.iterations, alpha=settings.alpha,
                         step=settings.step, volume=settings.volume,
                         pin_border=settings.pin_border, solver=settings.relax_solver.lower())
    return result, f"{relax.last_stats.moving_vertices} moving"


def checked_source_keys(source, only_checked):
    """The source's non-basis keys: all, or only those whose checkbox is on (not muted)."""
    keys = source.data.shape_keys
    if keys is None:
        return []
    return [k for k in keys.key_blocks
            if k != keys.reference_key and not (only_checked and k.mute)]


def transfer(sk, source, target, settings):
    """Inputs: source and target mesh objects (same connectivity). Output: dict name -> (n, 3)
    target-shaped keys. Raises sculptkit.Error with the CLI's message on a mismatch."""
    source_csr = engine.mesh_topology_arrays(source.data)
    target_csr = engine.mesh_topology_arrays(target.data)
    n_source, n_target = len(source.data.vertices), len(target.data.vertices)
    source_topology = sk.Topology.from_csr(*source_csr, n_source)
    target_topology = sk.Topology.from_csr(*target_csr, n_target)
    sk.check_same_connectivity(source_topology, target_topology, source.name, target.name)
    keys = checked_source_keys(source, settings.only_checked)
    if not keys:
        raise ValueError(f"{source.name}: has no shape keys to transfer")
    mask = None
    if settings.mask_group:
        mask = engine.group_weights(target, settings.mask_group)
    target_rest = engine.rest_positions(target.data)
    shapes = {k.name: engine.key_positions(k) for k in keys}
    solver = sk.TransferTarget(target_topology, target_rest, name=target.name)
    return solver.transfer(engine.rest_positions(source.data), shapes,
                           method=settings.method.lower(), mask=mask)


def write_keys(target, shapes):
    """Creates or replaces the target's keys by name (a Basis first if it has none)."""
    if target.data.shape_keys is None:
        target.shape_key_add(name="Basis", from_mix=False)
    blocks = target.data.shape_keys.key_blocks
    for name, positions in shapes.items():
        key = blocks.get(name) or target.shape_key_add(name=name, from_mix=False)
        engine.set_key_positions(key, positions)
