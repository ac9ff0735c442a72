"""Makes the solver's bad-input fixtures from committed gmsh meshes.

bad_inverted_tet.msh   patch_tet4.msh with the first two nodes of the first tetrahedron swapped
bad_degenerate_tet.msh patch_tet4.msh with the first tetrahedron's 4th node replaced by its 3rd
bad_far_node.msh       patch_tet4.msh with node 1 at x = 1e200 m
(bad_two_parts.msh and bad_prism_elements.msh come from solver_fixtures.geo, see README.)
"""
import pathlib

here = pathlib.Path(__file__).parent
src = (here / "../../verification/patch_tet4.msh").read_text().splitlines()


def edit(change):
    out, in_el, done, block_is_tet = [], False, False, False
    for line in src:
        t = line.split()
        if line.startswith("$Elements"):
            in_el = True
        elif in_el and not done and len(t) == 4 and t[2] == "4":
            block_is_tet = True  # entityDim entityTag elementType numElementsInBlock
        elif in_el and block_is_tet and not done and len(t) == 5:
            line = " ".join(change(t)) + " "
            done = True
        out.append(line)
    return "\n".join(out) + "\n"


(here / "bad_inverted_tet.msh").write_text(edit(lambda t: [t[0], t[2], t[1], t[3], t[4]]))
(here / "bad_degenerate_tet.msh").write_text(edit(lambda t: [t[0], t[1], t[2], t[3], t[3]]))


def far_node():
    out, in_nodes, done = [], False, False
    for line in src:
        if line.startswith("$Nodes"):
            in_nodes = True
        elif in_nodes and not done and line.split() == ["0", "0", "0"]:
            line, done = "1e200 0 0", True
        out.append(line)
    return "\n".join(out) + "\n"


# bad_far_node.msh: patch_tet4.msh with node 1 moved to x = 1e200 m (its elements' Jacobians
# are then ~1e200 or overflow: the message names the node's coordinates, not a sign)
(here / "bad_far_node.msh").write_text(far_node())
