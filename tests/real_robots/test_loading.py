"""Loading real robots: package:// resolution, whole-body URDFs, hulls, exclusions, warnings."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml

from a2ml_tamp import load_arm
from a2ml_tamp.arm.collision_bodies import choose_links
from a2ml_tamp.arm.descriptor import read_descriptor
from a2ml_tamp.arm.mesh_hulls import hull_cache_dir, hull_key
from a2ml_tamp.arm.model import Arm
from a2ml_tamp.arm.registry import descriptor_path
from a2ml_tamp.arm.urdf_resolution import MeshNotFoundError, PackageResolver, installed_prefixes
from a2ml_tamp.errors import RobotModelError
from a2ml_tamp.scene import CollisionWorld, Obstacle, Pose, Scene, Sphere
from tests.real_robots.conftest import ERD, copy_package, erd_root

ROMEO_URDF = "romeo_description/urdf/romeo.urdf"


def romeo_fields() -> dict:
    return yaml.safe_load(descriptor_path("romeo_right_arm").read_text())


def write_descriptor(folder: Path, fields: dict) -> Path:
    path = folder / "arm.yaml"
    path.write_text(yaml.safe_dump(fields), encoding="utf-8")
    return path


# -- resolution ------------------------------------------------------------------------------


def test_the_installed_prefix_holds_example_robot_data():
    shares = [p / "share" / "example-robot-data" for p in installed_prefixes()]
    assert any(share.is_dir() for share in shares)
    resolved = PackageResolver(Path("/nowhere/x.urdf")).resolve(f"{ERD}/{ROMEO_URDF}")
    assert resolved == (erd_root() / "robots" / ROMEO_URDF).resolve()


@pytest.mark.parametrize("variable", ["ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH"])
def test_ros_path_variables_are_searched_first(tmp_path, monkeypatch, variable):
    copy_package(
        tmp_path / "share" if variable == "AMENT_PREFIX_PATH" else tmp_path, "romeo_description"
    )
    monkeypatch.setenv(variable, str(tmp_path))
    resolved = PackageResolver(Path("/nowhere/x.urdf")).resolve(f"{ERD}/{ROMEO_URDF}")
    assert str(resolved).startswith(str(tmp_path.resolve()))


@pytest.mark.slow  # loads a whole-body robot
def test_package_dirs_of_the_descriptor_win(tmp_path):
    copy_package(tmp_path, "romeo_description")
    fields = romeo_fields()
    fields["package_dirs"] = [str(tmp_path)]
    descriptor = read_descriptor(write_descriptor(tmp_path, fields))
    assert str(descriptor.urdf_path).startswith(str(tmp_path.resolve()))
    first = [g.meshPath for g in Arm(descriptor).collision_model.geometryObjects]
    assert all(p.startswith((str(tmp_path.resolve()), str(hull_cache_dir()))) for p in first)
    # the second load reads every hull from the cache (keyed by content: the copy's meshes
    # are the installed ones')
    again = [g.meshPath for g in Arm(descriptor).collision_model.geometryObjects]
    assert all(p.startswith(str(hull_cache_dir())) for p in again)


def test_file_uris_and_relative_paths(tmp_path):
    package = copy_package(tmp_path, "romeo_description")
    urdf = package / "urdf" / "romeo.urdf"
    text = urdf.read_text()
    mesh_root = f"{ERD}/romeo_description/meshes/"
    text = text.replace(mesh_root + "V1/collision/RWristRoll", "../meshes/V1/collision/RWristRoll")
    text = text.replace(mesh_root, f"file://{package}/meshes/")
    assert "package://" not in text
    urdf.write_text(text)
    fields = romeo_fields()
    fields["urdf"] = str(urdf.relative_to(tmp_path))
    arm = Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    assert len(arm.collision_model.geometryObjects) == len(
        load_arm("romeo_right_arm").collision_model.geometryObjects
    )


def test_a_missing_arm_mesh_names_the_package_the_file_and_every_folder(tmp_path):
    package = copy_package(tmp_path, "romeo_description")
    (package / "meshes" / "V1" / "collision" / "RWristRoll.dae").unlink()
    fields = romeo_fields()
    fields["package_dirs"] = [str(tmp_path)]
    with pytest.raises(MeshNotFoundError) as caught:
        Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    message = str(caught.value)
    assert "package 'example-robot-data'" in message
    assert "robots/romeo_description/meshes/V1/collision/RWristRoll.dae" in message
    assert "link 'RWristRollLink'" in message
    assert (
        f"{tmp_path / 'example-robot-data'} (package_dirs: the package, without the file)"
        in message
    )


def test_a_package_found_nowhere_lists_every_folder_searched(tmp_path, monkeypatch):
    package = copy_package(tmp_path, "romeo_description")
    urdf = package / "urdf" / "romeo.urdf"
    urdf.write_text(
        urdf.read_text().replace(
            f"{ERD}/romeo_description/meshes/V1/collision/RWristRoll",
            "package://romeo_meshes/RWristRoll",
        )
    )
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(tmp_path / "ros"))
    fields = romeo_fields()
    fields["urdf"] = str(urdf)
    fields["package_dirs"] = [str(tmp_path / "mine")]
    with pytest.raises(MeshNotFoundError) as caught:
        Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    message = str(caught.value)
    assert "package 'romeo_meshes', file 'RWristRoll.dae'" in message
    for folder in (
        tmp_path / "mine",
        tmp_path / "ros",
        *[p / "share" for p in installed_prefixes()],
        urdf.parent,
    ):
        assert str(folder) in message
    assert "ROS_PACKAGE_PATH" in message and "AMENT_PREFIX_PATH" in message


def test_meshes_outside_the_arm_and_its_surroundings_are_never_read(tmp_path):
    package = copy_package(tmp_path, "romeo_description")
    text = (package / "urdf" / "romeo.urdf").read_text()
    legs = re.findall(r'filename="[^"]*/(?:LHip|RKnee|LAnkle)[^"]*"', text)
    assert legs, "Romeo's legs have collision meshes"
    for leg in (package / "meshes" / "V1" / "collision").glob("*Hip*"):
        leg.unlink()
    for leg in (package / "meshes" / "V1" / "collision").glob("*Knee*"):
        leg.unlink()
    fields = romeo_fields()
    fields["package_dirs"] = [str(tmp_path)]
    arm = Arm(read_descriptor(write_descriptor(tmp_path, fields)))  # no leg mesh is needed
    links = {arm.model.frames[g.parentFrame].name for g in arm.collision_model.geometryObjects}
    assert not any("Hip" in n or "Knee" in n or "Ankle" in n for n in links)


# -- whole body ------------------------------------------------------------------------------


def test_collision_bodies_are_the_arm_and_the_mount_subtree():
    arm = load_arm("romeo_right_arm")
    import xml.etree.ElementTree as ET

    chosen = choose_links(ET.fromstring(arm.urdf_text), arm.descriptor)
    assert chosen.mount == "torso"
    links = {arm.model.frames[g.parentFrame].name for g in arm.collision_model.geometryObjects}
    assert links <= chosen.arm | chosen.static
    assert {"torso", "HeadRollLink", "LElbowYawLink", "RElbowYawLink", "r_wrist"} <= links
    static = {g.name for g in arm.collision_model.geometryObjects if g.parentJoint == 0}
    assert "LElbowYawLink_0" in static and "RElbowYawLink_0" not in static
    assert arm.model.nq == 7


def test_static_links_listed_replace_the_default(tmp_path):
    fields = romeo_fields()
    fields["collision"]["static_links"] = ["torso", "LHipPitchLink"]
    arm = Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    static = {
        arm.model.frames[g.parentFrame].name
        for g in arm.collision_model.geometryObjects
        if g.parentJoint == 0
    }
    assert static == {"torso", "LHipPitchLink"}


def test_an_unknown_or_moving_static_link_is_refused(tmp_path):
    fields = romeo_fields()
    fields["collision"]["static_links"] = ["torsoo"]
    with pytest.raises(RobotModelError, match=r"unknown link\(s\) 'torsoo'.*torso"):
        Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    fields["collision"]["static_links"] = ["r_wrist"]
    with pytest.raises(RobotModelError, match="move with the arm"):
        Arm(read_descriptor(write_descriptor(tmp_path, fields)))


def test_a_misspelled_link_in_collision_exclude_is_refused(tmp_path):
    fields = romeo_fields()
    fields["collision"]["exclude"] = [["torso", "RElbowYawLnk"]]
    with pytest.raises(RobotModelError) as caught:
        Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    assert "unknown link 'RElbowYawLnk'" in str(caught.value)
    assert "collision.exclude[0]" in str(caught.value)


def test_locked_joints_are_held_at_their_values():
    arm = load_arm("romeo_right_arm")
    assert arm.joint_names == tuple(read_descriptor(descriptor_path("romeo_right_arm")).joints)
    assert arm.model.nq == 7


# -- hulls -----------------------------------------------------------------------------------


@pytest.mark.slow  # hulls of every mesh of a real robot
def test_meshes_become_convex_hulls_that_contain_them(tmp_path):
    hulls = load_arm("romeo_right_arm")
    fields = romeo_fields()
    fields["collision"]["mesh"] = "exact"
    exact = Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    assert {type(g.geometry).__name__ for g in hulls.collision_model.geometryObjects} == {"Convex"}
    assert {type(g.geometry).__name__ for g in exact.collision_model.geometryObjects} == {
        "BVHModelOBBRSS"
    }
    rng = np.random.default_rng(3)
    for _ in range(20):
        centre = hulls.shoulder_centre + rng.uniform(-0.5, 0.5, 3)
        scene = Scene(
            obstacles=(Obstacle("probe", Sphere(0.01), Pose.from_xyz_rpy(centre, (0, 0, 0))),)
        )
        q = rng.uniform(hulls.lower, hulls.upper)
        to_hull = CollisionWorld(hulls, scene).distances(q)
        to_mesh = CollisionWorld(exact, scene).distances(q)
        for pair, d_hull, d_mesh in zip(
            to_hull.pairs, to_hull.distance, to_mesh.distance, strict=True
        ):
            if pair.kind == "obstacle":
                assert d_hull <= d_mesh + 1e-9, pair  # conservative


def test_y_up_collada_meshes_are_turned_up_onto_their_links():
    """iCub's meshes are Collada files marked <up_axis>Y_UP</up_axis>; read as they are, each
    link's hull lay 90° off its joint (the head behind the neck, 132 mm from its inertial
    centre; each forearm across the chest, the right one 107 mm off). Turned up, the hulls sit
    where the URDF's inertial centres and the arm's own points put them."""
    arm = load_arm("icub_right_arm")
    q = np.clip(np.zeros(7), arm.lower, arm.upper)  # the arm hanging by the side
    pose = arm.pose(q)
    data = arm.model.createData()
    geometry = pin.GeometryData(arm.collision_model)
    pin.framesForwardKinematics(arm.model, data, q)
    pin.updateGeometryPlacements(arm.model, data, arm.collision_model, geometry)

    def points(name: str) -> np.ndarray:
        index = arm.collision_model.getGeometryId(f"{name}_0")
        placement = geometry.oMg[index]
        local = np.asarray(arm.collision_model.geometryObjects[index].geometry.points())
        return local @ placement.rotation.T + placement.translation

    def to_segment(point: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
        t = float(np.clip((point - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0))
        return float(np.linalg.norm(point - (a + t * (b - a))))

    forearm = points("r_forearm").mean(axis=0)
    upper_arm = points("r_upper_arm").mean(axis=0)
    # the hulls' vertex centroids from the link's bone: 33 and 19 mm (read as they are: 91, 92)
    assert to_segment(forearm, pose.elbow, pose.wrist) < 0.045
    assert to_segment(upper_arm, pose.shoulder, pose.elbow) < 0.045
    head = points("head")  # its lowest point 89 mm above S (was 39 mm below, behind the neck)
    assert head[:, 2].min() > pose.shoulder[2] + 0.05
    assert abs(head[:, 0].mean()) < 0.05  # over the chest (was 95 mm behind it)


def test_hulls_are_cached_by_content(tmp_path):
    mesh = (
        erd_root()
        / "robots"
        / "romeo_description"
        / "meshes"
        / "V1"
        / "collision"
        / "RWristRoll.dae"
    )
    copy = tmp_path / "moved.dae"
    copy.write_bytes(mesh.read_bytes())
    assert hull_key(copy, np.ones(3)) == hull_key(mesh, np.ones(3))
    assert hull_key(mesh, np.full(3, 2.0)) != hull_key(mesh, np.ones(3))
    copy.write_bytes(mesh.read_bytes() + b"\n")
    assert hull_key(copy, np.ones(3)) != hull_key(mesh, np.ones(3))
    load_arm("romeo_right_arm")
    assert (hull_cache_dir() / f"{hull_key(mesh, np.ones(3))}.obj").is_file()


# -- exclusions and warnings -------------------------------------------------------------------


def test_the_srdf_disabled_pairs_are_read(tmp_path):
    fields = romeo_fields()
    fields["collision"].pop("exclude")
    plain = Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    fields["srdf"] = f"{ERD}/romeo_description/srdf/romeo.srdf"
    with_srdf = Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    srdf = (erd_root() / "robots" / "romeo_description" / "srdf" / "romeo.srdf").read_text()
    listed = set(re.findall(r'link1="([^"]+)" link2="([^"]+)"', srdf))
    assert plain.collision_exclude == ()
    assert set(with_srdf.collision_exclude) <= listed and len(with_srdf.collision_exclude) > 100
    pairs = {frozenset((p.arm_body, p.other_body)) for p in CollisionWorld(with_srdf).pairs}
    for first, second in with_srdf.collision_exclude:
        assert frozenset((first, second)) not in pairs


def test_no_collision_geometry_is_a_warning():
    arm = load_arm("human_model_right_arm")
    assert any("no collision geometry" in w for w in arm.warnings)
    assert arm.summary()["warnings"] == list(arm.warnings)


@pytest.mark.slow  # loads a whole-body robot
def test_a_locked_joint_outside_its_limits_and_guessed_axes_are_warnings(tmp_path):
    fields = romeo_fields()
    fields["locked_joints"] = {"LElbowYaw": 3.0}
    arm = Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    assert any("locked joint 'LElbowYaw' = 3 is outside its limits" in w for w in arm.warnings)
    assert any("hand axes" in w and "guessed" in w for w in arm.warnings)
    fields["hand"].pop("axes_guessed")
    arm = Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    assert not any("guessed" in w for w in arm.warnings)


@pytest.mark.slow  # a whole-body robot's every pair
def test_culled_queries_equal_all_pairs_on_the_whole_body(tmp_path):
    arm = load_arm("romeo_right_arm")
    import xml.etree.ElementTree as ET

    arm_links = choose_links(ET.fromstring(arm.urdf_text), arm.descriptor).arm
    fields = romeo_fields()
    fields["collision"]["static_links"] = [
        link.get("name")
        for link in ET.fromstring(arm.urdf_text).findall("link")
        if link.find("collision") is not None and link.get("name") not in arm_links
    ]
    body = Arm(read_descriptor(write_descriptor(tmp_path, fields)))
    assert len(body.collision_model.geometryObjects) == 44
    world = CollisionWorld(body)
    assert world._culled and len(world.pairs) >= 100
    rng = np.random.default_rng(5)
    for q in rng.uniform(body.lower, body.upper, size=(100, 7)):
        distance, index = world.closest_pair(q)
        rows = world.distance_rows(q, 0.08)
        everything = world.distances(q)
        assert distance == pytest.approx(everything.distance.min(), abs=1e-12)
        assert everything.distance[index] == pytest.approx(distance, abs=1e-12)
        near = [
            str(p) for p, d in zip(everything.pairs, everything.distance, strict=True) if d < 0.08
        ]
        assert [str(p) for p in rows.pairs] == near
