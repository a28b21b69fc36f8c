"""Statistics that more than one of scripts/results' modules uses."""
import math


def paired(rows_a, law_a, variant_a, rows_b, law_b, variant_b):
    """Two laws from the same poses: (only a succeeded, only b succeeded, exact McNemar p)."""
    def success(rows, law, variant):
        return {r["pose"]: r["success"] == "1" for r in rows
                if r["law"] == law and r["variant"] == variant}
    a, b = success(rows_a, law_a, variant_a), success(rows_b, law_b, variant_b)
    poses = set(a) & set(b)
    only_a = sum(a[p] and not b[p] for p in poses)
    only_b = sum(b[p] and not a[p] for p in poses)
    n, k = only_a + only_b, min(only_a, only_b)
    p = min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n) if n else 1.0
    return only_a, only_b, p
