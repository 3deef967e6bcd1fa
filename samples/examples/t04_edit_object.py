"""t04: change a smart object from Python, validate it and save it.

    python3 t04_edit_object.py samples/objects/box.smobj /tmp/wide_box.smobj

Makes the box twice as wide, lets two agents stand in front of it, adds a "shake"
behaviour written in the textual syntax, and saves the result if it validates.
"""
import sys

import somod


def main(source: str, target: str) -> int:
    box = somod.load_object(source)
    body = box.part("body")
    x, y, z = body.geometry.size
    body.geometry.size = (x, 2 * y, z)
    box.position("front").capacity = 2
    box.behaviours += somod.parse_behaviours(
        "behaviour shake when held == true\n"
        "  wait 0.5  # let it settle in the hand\n"
        "  rest\n"
        "end\n")
    errors = [d for d in somod.validate_object(box) if d.is_error]
    for d in errors:
        print(d, file=sys.stderr)
    if errors:
        return 1
    somod.save_object(box, target)
    print(somod.print_behaviour(box.behaviour("shake")), end="")
    print("saved", target)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: t04_edit_object.py SOURCE.smobj TARGET.smobj")
    sys.exit(main(sys.argv[1], sys.argv[2]))
