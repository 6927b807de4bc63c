"""The deterministic test series of test_series.hpp, in plain Python (same IEEE operations in the
same order, so the values are bit-identical to what write_test_series stores)."""

BODY_NAMES = ["projectile", "bumper", "rear wall"]
MATERIAL_NAMES = ["Al 2017-T4", "Al 6061-T6"]
FRAMES = 3
FIRST_ID = 1 << 40


def count_of_frame(frame):
    return 5 if frame + 1 < FRAMES else 3


def expected_frame(frame):
    """Per-particle lists (x, y, z rows for the vector quantities) and the frame's time and step."""
    f = float(frame)
    rows = range(count_of_frame(frame))
    d = [float(i) for i in rows]
    return {
        "time_s": f * 1.25e-7,
        "step": frame * 100,
        "position": [[i * 0.1 + f * 0.001, i * 0.2 - f * 0.002, f * 1e-6 - i * 0.3] for i in d],
        "velocity": [[3000.0 + i, i * -1.5, f * 7.25] for i in d],
        "original_position": [[i * 0.1, i * 0.2, i * -0.3] for i in d],
        "id": [FIRST_ID + 977 * i for i in rows],
        "body": [i % 3 for i in rows],
        "material": [i % 2 for i in rows],
        "intact_bonds": [12 - i - frame for i in rows],
        "vertex_index": list(rows),
    }
