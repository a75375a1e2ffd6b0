"""Phrase templates and synonyms of the embedded instructions (R2R-style wording).

Each event of a route has its own list of templates; ``{r}`` is a room, ``{o}`` a piece of furniture, ``{d}`` a
direction, ``{s}`` a side ("left"/"right"). Synonyms are drawn per mention, so the same route is worded many
ways while the words that matter (direction, room, colour, object) stay tied to the route.
"""

from __future__ import annotations

INITIAL_TURN = [
    "turn {d}", "turn to your {d}", "face {d}", "turn {d} first", "start by turning {d}",
    "turn {d} to start", "begin by turning to the {d}", "rotate to your {d}",
]  # fmt: skip
INITIAL_AROUND = [
    "turn around", "turn around to face the other way", "turn all the way around", "spin around",
    "turn back the way you are facing", "start by turning around",
]  # fmt: skip
INITIAL_STRAIGHT = ["walk straight ahead", "go forward", "head straight", "move forward", "walk ahead"]
EXIT = [
    "walk out of the {r}", "exit the {r}", "leave the {r}", "head out of the {r}", "go out of the {r}",
    "step out of the {r}", "make your way out of the {r}", "get out of the {r}", "walk out of the {r} through the doorway",
    "exit the {r} through the door", "walk out the door of the {r}",
]  # fmt: skip
ENTER = [
    "walk into the {r}", "enter the {r}", "go through the doorway into the {r}", "continue into the {r}",
    "step into the {r}", "head into the {r}", "go into the {r}", "walk through the door into the {r}",
    "make your way into the {r}", "pass through the doorway to the {r}", "move into the {r}", "proceed into the {r}",
]  # fmt: skip
ENTER_HALL = [
    "walk into the {r}", "step out into the {r}", "go into the {r}", "enter the {r}", "head into the {r}",
    "walk out into the {r}",
]  # fmt: skip
ALONG_HALL = [
    "walk down the {r}", "go along the {r}", "follow the {r}", "continue down the {r}", "walk along the {r}",
    "head down the {r}", "keep going down the {r}", "move along the {r}",
]  # fmt: skip
THROUGH = [
    "walk through the {r}", "go through the {r}", "cross the {r}", "pass through the {r}", "continue through the {r}",
    "walk across the {r}", "head across the {r}", "walk straight through the {r}", "keep going through the {r}",
    "make your way through the {r}", "carry on through the {r}",
]  # fmt: skip
TURN = [
    "turn {d}", "take a {d}", "make a {d} turn", "go {d}", "hang a {d}", "take a {d} turn", "veer {d}",
    "turn to the {d}", "make a {d}", "swing {d}", "turn {d} again", "go to the {d}",
]  # fmt: skip
TURN_SLIGHT = ["bear {d}", "veer slightly {d}", "turn slightly {d}", "keep {d}", "curve {d}", "drift {d}"]
PASS = [
    "walk past the {o}", "go past the {o}", "pass the {o}", "continue past the {o}", "walk by the {o}",
    "go by the {o}", "move past the {o}", "head past the {o}", "keep walking past the {o}", "pass by the {o}",
    "walk beyond the {o}", "go beyond the {o}", "carry on past the {o}",
]  # fmt: skip
PASS_SIDE = [
    "walk past the {o} on your {s}", "pass the {o} on your {s}", "keep the {o} on your {s}",
    "go past the {o}, keeping it to your {s}", "walk with the {o} on your {s}", "pass the {o} to your {s}",
    "continue with the {o} on your {s}", "leave the {o} on your {s}",
]  # fmt: skip
TOWARDS = [
    "walk towards the {o}", "head towards the {o}", "go towards the {o}", "move towards the {o}",
    "walk toward the {o}", "head for the {o}", "aim for the {o}", "make your way towards the {o}",
    "walk in the direction of the {o}", "go straight towards the {o}",
]  # fmt: skip
STOP_AT = [
    "stop next to the {o}", "wait by the {o}", "stop in front of the {o}", "stop when you reach the {o}",
    "stop beside the {o}", "wait next to the {o}", "stand in front of the {o}", "stop near the {o}",
    "wait in front of the {o}", "stop right by the {o}", "come to a stop at the {o}", "halt beside the {o}",
    "stop once you get to the {o}", "stop close to the {o}", "your goal is next to the {o}",
    "wait just in front of the {o}", "stop facing the {o}",
]  # fmt: skip
STOP_AT_ROOM = [
    "stop next to the {o} in the {r}", "wait by the {o} in the {r}", "stop in front of the {o} in the {r}",
    "stop beside the {o} of the {r}", "wait near the {o} in the {r}", "stop at the {o} inside the {r}",
]  # fmt: skip
STOP_IN = [
    "stop in the {r}", "wait in the {r}", "stop once you are inside the {r}", "stop in the middle of the {r}",
    "wait inside the {r}", "stop as soon as you enter the {r}", "come to a stop in the {r}", "you are done in the {r}",
    "stand in the {r}", "halt in the {r}", "stop inside the {r}", "wait there in the {r}",
    "stop just inside the {r}", "wait once you reach the {r}", "end in the {r}",
]  # fmt: skip
STOP_PLAIN = [
    "stop there", "wait there", "stop", "and stop", "then stop", "stop and wait", "you have arrived", "that is the goal",
]  # fmt: skip
CONNECT = [", then ", " and ", ", and then ", ". Then ", ". Next, ", ". After that, ", ", ", ". Now ", ". ",
           ". Afterwards, ", ", after which "]  # fmt: skip
FINALLY = [". Finally, ", ". At last, ", ". There, ", ", and finally ", ". Once you are there, ", ". When you get there, ",
           ". From there, "]  # fmt: skip
STRAIGHT_FOR = [
    "walk straight for about {n} meters", "go forward roughly {n} metres", "continue straight for {n} meters",
    "keep walking straight for around {n} metres", "walk ahead about {n} meters",
]  # fmt: skip
NUMBER_WORDS = [
    "zero",
    "one",
    "two",
    "three",
    "four",
    "five",
    "six",
    "seven",
    "eight",
    "nine",
    "ten",
    "eleven",
    "twelve",
]
SIZE_WORDS = {"tall": ["tall", "high"], "low": ["low", "small"], "large": ["large", "big", "wide"]}
# synonyms: what a person may call a room kind / a furniture kind
ROOM_WORDS = {
    "living room": ["living room", "lounge", "family room", "sitting room", "den"], "kitchen": ["kitchen"],
    "bedroom": ["bedroom"], "guest room": ["guest room", "spare bedroom", "guest bedroom"],
    "bathroom": ["bathroom", "washroom", "restroom"], "dining room": ["dining room", "dining area", "dining hall"],
    "office": ["office", "study", "work room"], "laundry room": ["laundry room", "laundry", "utility room"],
    "playroom": ["playroom", "play room", "kids room"], "library": ["library", "reading room"],
    "game room": ["game room", "games room", "rec room"], "nursery": ["nursery", "baby room"],
    "gym": ["gym", "exercise room", "home gym", "fitness room", "workout room"],
    "hallway": ["hallway", "corridor", "hall", "passage", "passageway"],
}  # fmt: skip
OBJECT_WORDS = {
    "sofa": ["sofa", "couch", "settee"], "table": ["table"], "bed": ["bed"],
    "bookshelf": ["bookshelf", "bookcase", "shelves"], "cabinet": ["cabinet", "cupboard", "sideboard"],
    "armchair": ["armchair", "easy chair", "recliner"], "desk": ["desk", "writing desk"],
    "dresser": ["dresser", "chest of drawers"], "plant": ["plant", "potted plant", "houseplant"],
    "lamp": ["lamp", "floor lamp", "standing lamp"], "barrel": ["barrel", "drum"],
    "fridge": ["fridge", "refrigerator"], "wardrobe": ["wardrobe", "closet", "armoire"],
    "bathtub": ["bathtub", "tub", "bath"], "stove": ["stove", "oven", "cooker"],
    "washer": ["washer", "washing machine"], "piano": ["piano", "upright piano"],
    "nightstand": ["nightstand", "bedside table", "night table"],
    "tv stand": ["tv stand", "tv cabinet", "television stand", "media console"], "bench": ["bench"],
    "crib": ["crib", "cot", "baby bed"], "treadmill": ["treadmill", "running machine"], "vase": ["vase", "urn"],
}  # fmt: skip
DIRECTION_WORDS = {"left": ["left"], "right": ["right"]}
ROOM_WITH_PAINT = ["the {p} {r}", "the {p} {r}", "the {r} with {p} walls", "the {r} painted {p}"]

ALL_TEMPLATES = [
    *INITIAL_TURN, *INITIAL_AROUND, *INITIAL_STRAIGHT, *EXIT, *ENTER, *ENTER_HALL, *ALONG_HALL, *THROUGH, *TURN,
    *TURN_SLIGHT, *PASS, *PASS_SIDE, *TOWARDS, *STOP_AT, *STOP_AT_ROOM, *STOP_IN, *STOP_PLAIN, *STRAIGHT_FOR,
]  # fmt: skip
