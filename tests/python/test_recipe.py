"""The README's recipe ("Adding a feature, a law, a depth model, a perturbation, a robot model, a plant, a world or a command"),
checked for every registered part: each registry line names its file, and the files, rows and
sections that the recipe lists exist. A missing one fails with its name."""
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def read(root, rel):
    with open(os.path.join(root, rel), encoding="utf-8") as f:
        return f.read()


def entries(root, inc, macro):
    """(arguments, file comment) of each MACRO(...) line of a registry .inc."""
    out = []
    for line in read(root, inc).splitlines():
        m = re.match(r"\s*" + macro + r"\((.*)\)\s*//\s*(\S+)", line)
        if m:
            out.append(([a.strip() for a in m.group(1).split(",")], m.group(2)))
        elif line.strip().startswith(macro + "("):
            out.append((None, line.strip()))
    return out


def table_row(text, key):
    for line in text.splitlines():
        if line.startswith("| `" + key + "`"):
            return line
    return ""


def recipe_problems(root, exists=None):
    exists = exists or (lambda rel: os.path.exists(os.path.join(root, rel)))
    problems = []

    def need_file(rel, why):
        if not exists(rel):
            problems.append(f"{rel}: missing ({why})")
            return False
        return True

    def need_text(rel, needle, why):
        if need_file(rel, why) and needle not in read(root, rel):
            problems.append(f"{rel}: no {needle!r} ({why})")

    def commented(inc, macro):
        """The entries of a registry that name their file; the others are problems."""
        for args, comment in entries(root, inc, macro):
            if args is None:
                problems.append(f"{inc}: no file comment on {comment!r}")
            else:
                yield args, comment

    scen = read(root, "scenarios/README.md")
    tests_text = ""
    for d, _, files in os.walk(os.path.join(root, "tests")):
        if "fuzz" in d:
            continue
        for f in files:
            if f.endswith((".cc", ".py", ".sh")):
                tests_text += read(root, os.path.relpath(os.path.join(d, f), root))

    for args, comment in commented("src/features/feature_list.inc", "PMVS_FEATURE"):
        name, fn = args[0], args[1]
        need_text(f"src/features/{comment}", f"Jet {fn}(", f"feature {name}")
        if not re.search(r"\b" + name + r"\b", table_row(scen, "features")):
            problems.append(f"scenarios/README.md: feature {name} not in the `features` row")
        need_text("scripts/pmvs_report/figures.py", f'"{name}"', f"feature {name}'s label")

    law_row = table_row(scen, "law")
    for args, comment in commented("src/control/law_list.inc", "PMVS_LAW"):
        name, factory, key, params = args[0], args[1], args[2].strip('"'), args[3]
        rel = f"src/control/{comment}"
        need_text(rel, f"{factory}(", f"law {name}")
        if params != "NoLawParams":
            need_text(rel, f"{params}()", f"law {name}'s parameters")
            if not re.search(r"^\| `" + re.escape(key) + r"\.", scen, re.M):
                problems.append(f"scenarios/README.md: no `servo.{key}.*` row for law {name}")
        if f"`{name}`" not in law_row:
            problems.append(f"scenarios/README.md: law {name} not in the `law` row")

    for args, comment in commented("src/perturb/perturbation_list.inc", "PMVS_PERTURBATION"):
        key, make = args[0], args[-1]
        need_text("src/perturb/perturbations.h", f'#include "perturb/{comment}.h"',
                  f"perturbation {key}'s struct")
        need_file(f"src/perturb/{comment}.h", f"perturbation {key}")
        if make != "NoMechanism":
            need_text(f"src/perturb/{comment}.cc", f"{make}(", f"perturbation {key}")
        if f"#### `{key}`" not in scen:
            problems.append(f"scenarios/README.md: no #### `{key}` section (perturbation {key})")
        if not re.search(r"\b" + key + r"\b", tests_text):
            problems.append(f"tests/: no test names perturbation {key}")

    model_row = table_row(scen, "robot.model")
    robots = read(root, "docs/robot_models.md")
    for args, comment in commented("src/robot/robot_list.inc", "PMVS_ROBOT"):
        name, factory, mjcf = args[0], args[1], args[2].strip('"')
        need_text(f"src/robot/{comment}", f"{factory}(", f"robot model {name}")
        need_file(f"models/{mjcf}", f"robot model {name}'s MJCF")
        if f"`{name}`" not in model_row:
            problems.append(f"scenarios/README.md: robot model {name} not in the `robot.model` row")
        if f"`{name}`" not in robots:
            problems.append(f"docs/robot_models.md: no section on robot model {name}")

    direct = read(root, "docs/direct_laws.md")
    for args, comment in commented("src/features/dense_feature_list.inc", "PMVS_DENSE_FEATURE"):
        name, fn = args[0], args[1]
        need_text(f"src/features/{comment}", f"DenseFeatureValue {fn}(", f"dense feature {name}")
        if f"`{name}`" not in direct:
            problems.append(f"docs/direct_laws.md: dense feature {name} not named")

    depth_row = table_row(scen, "depth")
    for args, comment in commented("src/control/depth_list.inc", "PMVS_DEPTH"):
        name = args[0]
        for fn in set(args[1:3]):
            need_text(f"src/control/{comment}", f"InverseDepth {fn}(", f"depth model {name}")
        if f"`{name}`" not in depth_row:
            problems.append(f"scenarios/README.md: depth model {name} not in the `depth` row")

    arch = read(root, "docs/architecture.md")
    for args, comment in commented("src/plant/plant_list.inc", "PMVS_PLANT"):
        name, factory = args[0], args[1]
        need_text(f"src/plant/{comment}", f"{factory}(", f"plant {name}")
        if f"| `{name}` |" not in arch:
            problems.append(f"docs/architecture.md: plant {name} not in the plant table")

    scenes_doc = read(root, "docs/3d_scenes.md")
    worlds = os.path.join(root, "models", "worlds")
    for name in sorted(os.listdir(worlds)) if os.path.isdir(worlds) else []:
        if name.endswith(".xml"):
            rel = f"models/worlds/{name}"
            if f"| `{rel}` |" not in scenes_doc:
                problems.append(f"docs/3d_scenes.md: world {rel} not in \"Shipped worlds\"")
            if rel not in tests_text:
                problems.append(f"tests/: no test names world {rel}")

    readme = read(root, "README.md")
    for args, comment in commented("src/app/command_list.inc", "PMVS_COMMAND"):
        rel = f"src/app/{comment}"
        need_text(rel, f"{args[0]}(", f"command {comment}")
        command = comment[len("cmd_"):-len(".cc")].replace("_", "-")
        if f"| `pmvs {command}" not in readme:
            problems.append(f"README.md: no `pmvs {command}` row in \"Command line\"")
    return problems


def test_every_registered_part_has_the_files_of_the_recipe():
    assert recipe_problems(ROOT) == []


def test_a_missing_file_is_named():
    gone = {"src/control/pgm_law.cc", "models/free_camera.xml", "src/perturb/exposure.h"}
    problems = recipe_problems(ROOT, exists=lambda rel: rel not in gone and
                               os.path.exists(os.path.join(ROOT, rel)))
    for rel in gone:
        assert any(p.startswith(rel + ": missing") for p in problems), (rel, problems)
