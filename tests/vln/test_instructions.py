"""Instructions: templates and vocabulary sizes, grounding by construction, unambiguous names, tokens."""

from __future__ import annotations

import numpy as np

from spikevla_cli.vln.embedded.geodesic import VisGraph
from spikevla_cli.vln.embedded.house import generate_house
from spikevla_cli.vln.embedded.instructions import (
    Namer,
    Route,
    describe_path,
    encode,
    generator_vocab,
    tokenize,
)
from spikevla_cli.vln.embedded.templates import ALL_TEMPLATES


def test_template_and_vocabulary_sizes() -> None:
    assert len(set(ALL_TEMPLATES)) >= 150
    words = generator_vocab()
    assert (
        words[:3] == ["<PAD>", "<UNK>", "<EOS>"] and len(words) - 3 >= 250 and words[3:] == sorted(words[3:])
    )
    ids = encode("turn left by the blue sofa", words, max_len=8)
    assert len(ids) == 8 and ids[-1] == 0 and words[ids[1]] == "left" and 1 not in ids
    assert encode("zyzzyva", words, 3) == [1, 0, 0]


def _route(house, visible: set[str]):
    g = VisGraph(house, 0.1)
    hall = next(r for r in house.rooms if r.kind == "hallway")
    ob = next(o for o in house.landmarks if o.room != hall.name)
    start = np.array([(hall.bounds[0] + hall.bounds[2]) / 2, (hall.bounds[1] + hall.bounds[3]) / 2])
    f = np.array([np.cos(ob.facing), np.sin(ob.facing)])
    goal = np.asarray(ob.center) + f * (max(ob.size[:2]) + 0.6)
    path = g.path(start, goal)
    dense = np.concatenate(
        [
            np.linspace(a, b, max(2, int(np.linalg.norm(b - a) / 0.25)))
            for a, b in zip(path, path[1:], strict=False)
        ]
    )
    return Route(dense, 0.0, goal, ob, visible), ob


def test_only_visible_pieces_in_entered_rooms_or_the_goal_are_named() -> None:
    house = generate_house(0)
    route, goal = _route(house, visible=set())
    describe_path(house, route, np.random.default_rng(0))
    assert route.mentioned == [goal.name]  # nothing visible: only the goal is named
    everything = {o.name for o in house.landmarks}
    for seed in range(10):
        route, goal = _route(house, visible=everything)
        text = describe_path(house, route, np.random.default_rng(seed))
        rooms = {house.room_at(*p).name for p in route.path}
        for name in route.mentioned:
            ob = next(o for o in house.landmarks if o.name == name)
            assert name == goal.name or ob.room in rooms
        assert text[0].isupper() and text.endswith(".")


def test_names_are_unambiguous_and_wording_varies() -> None:
    house = generate_house(1)
    nm = Namer(house, np.random.default_rng(0))
    for o in house.landmarks:
        name = nm.obj(o)
        twins = [x for x in house.landmarks if x.kind == o.kind and x.colour == o.colour]
        if len(twins) > 1:
            assert " in " in name  # (colour, kind) repeats in the house: the room is said too
    route, _ = _route(house, {o.name for o in house.landmarks})
    texts = {describe_path(house, route, np.random.default_rng(s)) for s in range(8)}
    assert len(texts) == 8
    assert all(set(tokenize(t)) <= set(generator_vocab()) for t in texts)
