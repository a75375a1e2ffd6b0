"""What the houses are made of: room kinds, furniture kinds and sizes, colours, wall paints, floor materials.

Sizes are full extents in metres (typical catalogue furniture). Colour and paint names are the words the
instructions use, so they are kept distinct from each other (furniture "blue" vs wall paint "light blue" is
fine: the paint is always said with "walls").
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np

HALLWAY = "hallway"
# (kind, relative frequency) of the rooms off the hallway; a house always has one living room and one kitchen
ROOM_KINDS = [
    ("bedroom", 3.0), ("bathroom", 1.5), ("dining room", 1.0), ("office", 1.0), ("laundry room", 0.6),
    ("playroom", 0.6), ("library", 0.6), ("living room", 0.5), ("guest room", 0.8), ("game room", 0.5),
    ("nursery", 0.4), ("gym", 0.4),
]  # fmt: skip
# kind -> (shape, length along the wall, depth, height)
FURNITURE = {
    "sofa": ("box", 1.9, 0.85, 0.8), "table": ("box", 1.3, 0.8, 0.75), "bed": ("box", 2.0, 1.5, 0.6),
    "bookshelf": ("box", 1.2, 0.4, 1.9), "cabinet": ("box", 1.0, 0.5, 1.0), "armchair": ("box", 0.9, 0.9, 0.9),
    "desk": ("box", 1.2, 0.6, 0.75), "dresser": ("box", 1.0, 0.5, 1.2), "plant": ("cylinder", 0.6, 0.6, 1.3),
    "lamp": ("cylinder", 0.4, 0.4, 1.7), "barrel": ("cylinder", 0.7, 0.7, 0.9), "fridge": ("box", 0.8, 0.7, 1.8),
    "wardrobe": ("box", 1.4, 0.6, 2.0), "bathtub": ("box", 1.7, 0.8, 0.6), "stove": ("box", 0.7, 0.65, 0.9),
    "washer": ("box", 0.65, 0.65, 0.9), "piano": ("box", 1.5, 0.6, 1.2), "nightstand": ("box", 0.5, 0.45, 0.6),
    "tv stand": ("box", 1.6, 0.45, 0.6), "bench": ("box", 1.4, 0.45, 0.5), "crib": ("box", 1.3, 0.75, 1.0),
    "treadmill": ("box", 1.8, 0.8, 0.5), "vase": ("cylinder", 0.35, 0.35, 1.0),
}  # fmt: skip
ROOM_FURNITURE = {
    "living room": [
        "sofa",
        "armchair",
        "table",
        "bookshelf",
        "lamp",
        "plant",
        "tv stand",
        "piano",
        "cabinet",
    ],
    "kitchen": ["fridge", "stove", "table", "cabinet", "plant", "barrel", "bench"],
    "bedroom": ["bed", "dresser", "wardrobe", "nightstand", "lamp", "desk", "armchair", "plant"],
    "guest room": ["bed", "dresser", "wardrobe", "nightstand", "armchair", "lamp", "vase"],
    "bathroom": ["bathtub", "cabinet", "plant", "washer", "vase"],
    "dining room": ["table", "cabinet", "plant", "lamp", "bookshelf", "bench", "vase"],
    "office": ["desk", "bookshelf", "armchair", "cabinet", "lamp", "plant", "sofa"],
    "laundry room": ["washer", "cabinet", "barrel", "bench"],
    "playroom": ["sofa", "table", "bookshelf", "armchair", "plant", "barrel", "piano"],
    "library": ["bookshelf", "armchair", "desk", "lamp", "sofa", "vase"],
    "game room": ["table", "sofa", "armchair", "tv stand", "piano", "barrel"],
    "nursery": ["crib", "dresser", "armchair", "lamp", "plant"],
    "gym": ["treadmill", "bench", "barrel", "plant"],
    HALLWAY: ["plant", "lamp", "vase"],
}
COLOURS = [
    ("red", (0.85, 0.12, 0.10)), ("green", (0.12, 0.62, 0.20)), ("blue", (0.12, 0.25, 0.85)),
    ("yellow", (0.95, 0.85, 0.10)), ("white", (0.96, 0.96, 0.96)), ("black", (0.06, 0.06, 0.06)),
    ("orange", (0.98, 0.50, 0.05)), ("purple", (0.50, 0.15, 0.65)), ("pink", (0.98, 0.55, 0.70)),
    ("brown", (0.45, 0.27, 0.12)), ("grey", (0.50, 0.50, 0.52)),
]  # fmt: skip
WALL_PAINTS = [
    ("beige", (0.87, 0.80, 0.66)), ("cream", (0.96, 0.93, 0.82)), ("light blue", (0.66, 0.80, 0.92)),
    ("mint", (0.68, 0.90, 0.76)), ("peach", (0.98, 0.78, 0.64)), ("lavender", (0.78, 0.72, 0.90)),
    ("pale yellow", (0.97, 0.93, 0.62)), ("light grey", (0.78, 0.78, 0.78)), ("olive", (0.62, 0.62, 0.40)),
    ("teal", (0.35, 0.64, 0.64)), ("salmon", (0.92, 0.58, 0.52)), ("sky blue", (0.50, 0.72, 0.95)),
]  # fmt: skip
# floor material -> (texture file in scenes/embedded/textures, tint rgb, repeats per metre)
FLOOR_MATERIALS = {
    "wood": ("wood.png", (0.72, 0.52, 0.34), 0.5), "dark wood": ("wood.png", (0.42, 0.28, 0.18), 0.5),
    "tiles": ("tiles.png", (0.92, 0.92, 0.88), 1.0), "blue tiles": ("tiles.png", (0.62, 0.78, 0.90), 1.0),
    "carpet": ("carpet.png", (0.55, 0.42, 0.60), 1.0), "green carpet": ("carpet.png", (0.45, 0.62, 0.40), 1.0),
    "stone": ("stone.png", (0.70, 0.68, 0.64), 0.5),
}  # fmt: skip
_FLOORS = {
    "kitchen": ["tiles", "stone"], "bathroom": ["blue tiles", "tiles"], "laundry room": ["tiles", "stone"],
    "bedroom": ["carpet", "wood"], "guest room": ["carpet", "wood"], "nursery": ["green carpet", "carpet"],
    "playroom": ["green carpet", "carpet"], "gym": ["stone", "green carpet"], HALLWAY: ["dark wood", "stone"],
}  # fmt: skip


def floor_material(kind: str, rng: np.random.Generator) -> str:
    options = _FLOORS.get(kind, ["wood", "dark wood"])
    return options[int(rng.integers(len(options)))]
