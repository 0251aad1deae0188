"""The real `gltex serve` on loopback (a subprocess with one worker process) driven over
HTTP: the sample scene textured, downloaded and loaded with trimesh, a pose update and a
re-texture, thumbnails, and bad requests (corrupt photo, '..' paths, missing token,
oversized upload, decompression bomb) answered with the right 4xx or failed state while
the other jobs finish; a worker killed mid-job and a server restart lose nothing."""

from __future__ import annotations

import io
import shutil
import struct
import time
import zlib

import numpy as np
import pytest

from gltex.service.launcher import ServiceProcess, kill_worker, pid_alive, wait_job
from gltex.service.store import JobStore

TOKEN = "s3cret-test-token"
MAX_UPLOAD_MB = 1.0
# small, fast texture jobs: the checks are about the service, not texture quality
FAST = {"max_texels": 300000, "thumbnail_size": 128}


@pytest.fixture(scope="module")
def sample_dir(tmp_path_factory, gl):
    from gltex.sample import generate_sample

    root = tmp_path_factory.mktemp("service_sample")
    generate_sample(root / "sample", small=True, n_photos=14, gl=gl)
    return root / "sample"


@pytest.fixture(scope="module")
def service(tmp_path_factory, sample_dir):
    data = tmp_path_factory.mktemp("service") / "data"
    shutil.copytree(sample_dir, data / "sample")
    # the same scene with one photo cut short: its header is fine, its pixels are not
    shutil.copytree(sample_dir, data / "bad")
    photo = data / "bad" / "images" / "IMG_0005.jpg"
    photo.write_bytes(photo.read_bytes()[: photo.stat().st_size * 2 // 5])
    svc = ServiceProcess(data, token=TOKEN, workers=1,
                         extra=["--lease-s", "3", "--max-upload-mb", str(MAX_UPLOAD_MB),
                                "--max-image-mp", "1"])
    svc.start()
    yield svc
    svc.stop()


@pytest.fixture(scope="module")
def client(service):
    with service.client() as c:
        yield c


@pytest.fixture(scope="module")
def scene_id(client):
    r = client.post("/scenes", json={"mesh": "sample/mesh.ply", "colmap": "sample/sparse",
                                     "images": "sample/images", "name": "sample"})
    assert r.status_code == 201, r.text
    return r.json()["id"]


@pytest.fixture(scope="module")
def textured(client, scene_id):
    """A completed texture job on the sample scene (with a job on a corrupt scene queued
    beside it)."""
    r = client.post("/scenes", json={"mesh": "bad/mesh.ply", "colmap": "bad/sparse",
                                     "images": "bad/images"})
    assert r.status_code == 201, r.text  # headers are fine: the photo fails when decoded
    bad = client.post("/jobs", json={"kind": "texture", "scene_id": r.json()["id"],
                                     "options": FAST}).json()
    good = client.post("/jobs", json={"kind": "texture", "scene_id": scene_id,
                                      "options": {**FAST, "formats": ["glb", "obj"]}})
    assert good.status_code == 201, good.text
    early = client.get(f"/jobs/{good.json()['id']}/files/model.glb")
    assert early.status_code == 409  # nothing is served before the job completes
    return {"good": wait_job(client, good.json()["id"], 240),
            "bad": wait_job(client, bad["id"], 240)}


def _png_header_only(side: int) -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data)))

    ihdr = struct.pack(">IIBBBBB", side, side, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr)
            + chunk(b"IDAT", zlib.compress(b"\0" * 1000)) + chunk(b"IEND", b""))


def _mesh_area(vertices, faces):
    tri = vertices[faces]
    return 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]),
                                axis=1).sum()


# --- security and limits ---------------------------------------------------------------

def test_token_is_required_everywhere_but_health(service):
    import httpx

    assert httpx.get(service.url + "/health").status_code == 200
    for path in ("/jobs", "/scenes", "/openapi.json", "/workers"):
        assert httpx.get(service.url + path).status_code == 401
        r = httpx.get(service.url + path, headers={"Authorization": "Bearer wrong"})
        assert r.status_code == 401 and r.headers["www-authenticate"] == "Bearer"
        r = httpx.get(service.url + path, headers={"Authorization": f"Bearer {TOKEN}"})
        assert r.status_code == 200


def test_paths_outside_the_data_folder_are_refused(service, client, tmp_path):
    outside = tmp_path / "outside"
    shutil.copytree(service.data_dir / "sample" / "sparse", outside / "sparse")
    (service.data_dir / "escape").symlink_to(outside, target_is_directory=True)
    base = {"mesh": "sample/mesh.ply", "colmap": "sample/sparse", "images": "sample/images"}
    for key, bad in [("mesh", "../data/sample/mesh.ply"), ("mesh", "/etc/passwd"),
                     ("colmap", "sample/../../outside/sparse"), ("colmap", "escape/sparse")]:
        r = client.post("/scenes", json={**base, key: bad})
        assert r.status_code == 400, (bad, r.text)
        assert "data folder" in r.json()["detail"] or "'..'" in r.json()["detail"]
    r = client.put("/uploads/%2e%2e/%2e%2e/evil.txt", content=b"x")
    assert r.status_code == 400
    assert not (service.data_dir.parent / "evil.txt").exists()
    r = client.post("/scenes", json={**base, "extra": 1})
    assert r.status_code == 422  # unknown fields are refused
    r = client.post("/scenes", json={**base, "mesh": "sample/nothing.ply"})
    assert r.status_code == 422 and "not found" in r.json()["detail"]


def test_uploads_size_and_image_limits(service, client):
    body = bytes(range(256)) * 1000
    r = client.put("/uploads/site/notes.bin", content=body)
    assert r.status_code == 201, r.text
    assert (service.data_dir / "uploads" / "site" / "notes.bin").read_bytes() == body
    big = b"\0" * int(MAX_UPLOAD_MB * 2**20 + 1)
    r = client.put("/uploads/site/big.bin", content=big)
    assert r.status_code == 413
    r = client.put("/uploads/site/big2.bin", content=iter([big[:600000], big[600000:]]))
    assert r.status_code == 413  # streamed without Content-Length: stopped at the limit
    left = [p.name for p in (service.data_dir / "uploads").rglob("*") if p.is_file()]
    assert left == ["notes.bin"]  # no partial file anywhere
    # PNGs whose headers claim 3000 x 3000 (over the service's 1 MP) and 20000 x 20000
    # pixels (over PIL's own bomb limit) with a few bytes of data: decompression bombs
    for side in (3000, 20000):
        r = client.put(f"/uploads/site/bomb{side}.png", content=_png_header_only(side))
        assert r.status_code == 413, r.text
    assert "3000x3000" in client.put("/uploads/site/b.png",
                                     content=_png_header_only(3000)).json()["detail"]
    r = client.put("/uploads/site/garbage.jpg", content=b"not a jpeg at all")
    assert r.status_code == 422 and "not a readable image" in r.json()["detail"]


def test_bad_job_requests_get_clear_4xx(client, scene_id):
    r = client.post("/jobs", json={"kind": "texture", "scene_id": scene_id,
                                   "options": {"mode": "best"}})
    assert r.status_code == 422
    r = client.post("/jobs", json={"kind": "texture", "scene_id": scene_id,
                                   "options": {"gsd": -1}})
    assert r.status_code == 422
    r = client.post("/jobs", json={"kind": "render", "scene_id": scene_id})
    assert r.status_code == 422
    r = client.post("/jobs", json={"kind": "texture", "scene_id": "nope"})
    assert r.status_code == 404
    assert client.get("/jobs/nope").status_code == 404


# --- texturing, results, thumbnails ----------------------------------------------------

def test_texture_job_result_loads_and_matches_the_mesh(service, client, textured,
                                                       sample_dir):
    import trimesh

    job = textured["good"]
    assert job["state"] == "completed", job["error"]
    assert job["progress"] == 1.0 and job["attempts"] == 1
    names = {f["name"] for f in client.get(f"/jobs/{job['id']}/files").json()}
    assert {"model.glb", "model.obj", "model.json", "model_thumbnail.png"} <= names
    r = client.get(f"/jobs/{job['id']}/files/model.glb")
    assert r.status_code == 200
    glb = trimesh.load(io.BytesIO(r.content), file_type="glb", force="mesh")
    ref = trimesh.load(sample_dir / "mesh.ply", force="mesh", process=False)
    assert len(glb.faces) == len(ref.faces)
    # the Y-up rotation of the glTF scene keeps areas: same surface as the input mesh
    assert _mesh_area(glb.vertices, glb.faces) == pytest.approx(
        _mesh_area(ref.vertices, ref.faces), rel=1e-5)
    r = client.get(f"/jobs/{job['id']}/files/%2e%2e/%2e%2e/jobs.sqlite")
    assert r.status_code == 400


def test_corrupt_photo_fails_its_job_with_the_reason(textured):
    bad = textured["bad"]
    assert bad["state"] == "failed"
    assert "IMG_0005.jpg" in bad["error"] and "readable" in bad["error"]
    assert textured["good"]["state"] == "completed"  # the worker carried on


def test_thumbnail_of_the_asked_size(service, client, textured):
    from PIL import Image

    from gltex.thumbnail import BACKGROUND

    job_id = textured["good"]["id"]
    r = client.get(f"/jobs/{job_id}/thumbnail.png", params={"size": 96})
    assert r.status_code == 200 and r.headers["content-type"] == "image/png"
    im = np.asarray(Image.open(io.BytesIO(r.content)).convert("RGB"))
    assert im.shape == (72, 96, 3)
    centre = im[24:48, 32:64].reshape(-1, 3)
    assert (np.abs(centre.astype(int) - BACKGROUND).sum(1) > 30).mean() > 0.5  # the model
    assert len(list((service.data_dir / "thumbs" / job_id).glob("96_*.png"))) == 1
    again = client.get(f"/jobs/{job_id}/thumbnail.png", params={"size": 96})
    assert again.content == r.content  # served from the cache
    # a camera far away looking away from the building sees only background
    away = '{"center": [0, 0, 1000], "target": [0, 1, 1000]}'
    r = client.get(f"/jobs/{job_id}/thumbnail.png", params={"size": 64, "camera": away})
    assert r.status_code == 200
    im = np.asarray(Image.open(io.BytesIO(r.content)).convert("RGB"))
    assert im.shape == (48, 64, 3) and (im == BACKGROUND).all()
    assert client.get(f"/jobs/{job_id}/thumbnail.png", params={"size": 5}).status_code == 422
    bad = client.get(f"/jobs/{job_id}/thumbnail.png", params={"camera": '{"center": 1}'})
    assert bad.status_code == 422


def _images_txt_poses(path):
    """{name: (qvec, tvec)} parsed straight from a COLMAP images.txt."""
    lines = [l for l in open(path).read().splitlines() if l and not l.startswith("#")]
    out = {}
    for header in lines[0::2]:
        f = header.split()
        out[f[9]] = ([float(x) for x in f[1:5]], [float(x) for x in f[5:8]])
    return out


def test_pose_update_and_retexture(service, client, scene_id, textured, sample_dir):
    perturbed = _images_txt_poses(sample_dir / "sparse_perturbed" / "images.txt")
    true = _images_txt_poses(sample_dir / "sparse" / "images.txt")
    name = "IMG_0003.jpg"
    q, t = perturbed[name]
    r = client.post(f"/scenes/{scene_id}/poses",
                    json={"poses": {name: {"qvec": q, "tvec": t}}, "retexture": FAST})
    assert r.status_code == 200, r.text
    assert r.json()["changed"] == [name] and r.json()["scene"]["version"] == 2
    poses = client.get(f"/scenes/{scene_id}").json()["poses"]
    np.testing.assert_allclose(poses[name]["tvec"], t, atol=1e-9)
    np.testing.assert_allclose(np.abs(np.dot(poses[name]["qvec"], q)), np.linalg.norm(q),
                               atol=1e-9)
    np.testing.assert_allclose(poses["IMG_0004.jpg"]["tvec"], true["IMG_0004.jpg"][1])
    job = wait_job(client, r.json()["job"]["id"], 240)
    assert job["state"] == "completed", job["error"]
    assert job["scene_version"] == 2
    if job["result"]["texturing"]["resident"]:
        assert job["result"]["texturing"]["path"] == "retexture"
        assert job["result"]["texturing"]["changed_photos"] == [name]
    glb = client.get(f"/jobs/{job['id']}/files/model.glb")
    import trimesh

    assert len(trimesh.load(io.BytesIO(glb.content), file_type="glb", force="mesh").faces) \
        == textured["good"]["result"]["report"]["n_faces"]
    # a whole uploaded images.txt puts the true pose back: only that photo changes
    text = (sample_dir / "sparse" / "images.txt").read_text()
    assert client.put("/uploads/fix/images.txt", content=text).status_code == 201
    r = client.post(f"/scenes/{scene_id}/poses", json={"images_file": "uploads/fix/images.txt"})
    assert r.status_code == 200 and r.json()["changed"] == [name], r.text
    assert r.json()["scene"]["version"] == 3
    r = client.post(f"/scenes/{scene_id}/poses", json={"images_txt": text})
    assert r.status_code == 200 and r.json()["changed"] == []
    r = client.post(f"/scenes/{scene_id}/poses", json={"images_txt": "1 2 3\n"})
    assert r.status_code == 422 and "images_txt" in r.json()["detail"]
    r = client.post(f"/scenes/{scene_id}/poses", json={"images_file": "../images.txt"})
    assert r.status_code == 400
    r = client.post(f"/scenes/{scene_id}/poses",
                    json={"poses": {"IMG_9999.jpg": {"qvec": q, "tvec": t}}})
    assert r.status_code == 422 and "IMG_9999.jpg" in r.json()["detail"]
    r = client.post(f"/scenes/{scene_id}/poses", json={"poses": {name: {"qvec": [0, 0, 0, 0],
                                                                        "tvec": t}}})
    assert r.status_code == 422


def test_cancel_queued_and_finished_jobs(client, scene_id, textured):
    # the worker is busy with the first; the second is cancelled while queued
    first = client.post("/jobs", json={"kind": "visibility", "scene_id": scene_id}).json()
    second = client.post("/jobs", json={"kind": "visibility", "scene_id": scene_id}).json()
    r = client.post(f"/jobs/{second['id']}/cancel")
    # queued: cancelled now; already claimed: it ends cancelled all the same
    assert r.status_code == 200 and r.json()["cancel_requested"] or \
        r.json()["state"] == "cancelled", r.text
    assert wait_job(client, second["id"], 120)["state"] == "cancelled"
    assert wait_job(client, first["id"], 120)["state"] == "completed"
    assert client.post(f"/jobs/{first['id']}/cancel").status_code == 409
    assert client.get(f"/jobs/{second['id']}/files").status_code == 409


def _wait_running(client, job_id, timeout_s=120, *, finished_ok=False):
    """The job once it runs a stage; with ``finished_ok``, or once it completed (a short
    job can finish between two polls)."""
    deadline = time.monotonic() + timeout_s
    while True:
        job = client.get(f"/jobs/{job_id}").json()
        if job["state"] == "running" and job["stage"] not in (None, "starting"):
            return job
        if finished_ok and job["state"] == "completed":
            return job
        assert time.monotonic() < deadline and job["state"] in ("queued", "running"), job
        time.sleep(0.05)


def test_cancel_a_running_job(service, client, scene_id):
    # a cancel that the service answered with cancel_requested wins, however close to
    # its end the job is; one that came after the job completed gets 409: try another,
    # with twice the texels (a faster machine or build finishes small jobs between polls)
    for attempt in range(6):
        job = client.post("/jobs", json={"kind": "texture", "scene_id": scene_id, "options": {
            **FAST, "mode": "atlas", "max_texels": FAST["max_texels"] << attempt}}).json()
        if _wait_running(client, job["id"], finished_ok=True)["state"] == "completed":
            continue
        r = client.post(f"/jobs/{job['id']}/cancel")
        if r.status_code == 200 and r.json()["cancel_requested"]:
            break
        assert wait_job(client, job["id"], 120)["state"] == "completed", r.text
    else:
        pytest.fail("six atlas jobs each completed before the cancel request")
    done = wait_job(client, job["id"], 120)
    assert done["state"] == "cancelled" and done["error"] == "cancelled on request"
    assert not (service.data_dir / "results" / job["id"]).exists()


def test_adjust_and_select_jobs_run_the_api(service, client, scene_id):
    """adjust and select jobs take typed options (no command line is built) and run
    gltex.adjust / gltex.select in the worker; the refined model of an adjust job can
    become the scene's poses."""
    import json

    r = client.post("/jobs", json={"kind": "adjust", "scene_id": scene_id,
                                   "options": {"args": {"gcp": "sample/gcp.json"}}})
    assert r.status_code == 422 and "args" in r.text
    r = client.post("/jobs", json={"kind": "adjust", "scene_id": scene_id,
                                   "options": {"gcp": "jobs.sqlite"}})
    assert r.status_code == 422 and "service's own files" in r.json()["detail"]
    adjust = client.post("/jobs", json={"kind": "adjust", "scene_id": scene_id,
                                        "options": {"gcp": "sample/gcp.json"}})
    assert adjust.status_code == 201, adjust.text
    select = client.post("/jobs", json={"kind": "select", "scene_id": scene_id,
                                        "options": {"max_images": 4}})
    assert select.status_code == 201, select.text
    job = wait_job(client, adjust.json()["id"], 120)
    assert job["state"] == "completed", job["error"]
    files = {f["name"] for f in client.get(f"/jobs/{job['id']}/files").json()}
    assert {"adjust/cameras.txt", "adjust/images.txt", "adjust/points3D.txt",
            "report.json"} <= files
    report = json.loads(client.get(f"/jobs/{job['id']}/files/report.json").content)
    assert report["datum"] == job["result"]["report"]["datum"]
    assert report["options"]["tie_sigma_px"] == 1.0 and np.isfinite(report["sigma0"])
    assert len(report["photos"]) == 14 and "sigma0" in job["result"]["summary"]
    r = client.post(f"/scenes/{scene_id}/poses",
                    json={"images_file": f"results/{job['id']}/adjust/images.txt"})
    assert r.status_code == 200, r.text
    job = wait_job(client, select.json()["id"], 240)
    assert job["state"] == "completed", job["error"]
    selected = job["result"]["selected"]
    assert 1 <= len(selected) <= 4
    chosen = json.loads(client.get(f"/jobs/{job['id']}/files/select/selection.json").content)
    assert chosen["selected"] == selected
    assert "select/report.html" in {f["name"] for f in
                                    client.get(f"/jobs/{job['id']}/files").json()}


def test_worker_killed_mid_job_is_retried(service, client, scene_id):
    store = JobStore(service.data_dir / "jobs.sqlite")
    # The kill is only a kill mid-job if the job is still running when the worker dies:
    # kill_worker says which job the dead worker still held. A job that finished before
    # the kill landed (the worker died idle) is no test of the retry: take another one.
    for attempt in range(6):
        # new options: a full texture run, with 4x FAST's texels and twice as many at each
        # attempt, so that it runs long enough for the kill to land
        options = {**FAST, "colour_adjust": False,
                   "max_texels": (4 * FAST["max_texels"]) << attempt}
        job = client.post("/jobs", json={"kind": "texture", "scene_id": scene_id,
                                         "options": options}).json()
        running = _wait_running(client, job["id"], finished_ok=True)
        if running["state"] == "completed":  # finished between two polls: take another
            continue
        (worker,) = [w for w in client.get("/workers").json() if w["id"] == running["worker"]]
        hit = kill_worker(store, worker)
        if hit is not None:
            break
        assert wait_job(client, job["id"], 240)["state"] == "completed"
    else:
        pytest.fail("six texture jobs each finished before the SIGKILL reached them")
    assert hit.id == job["id"] and hit.attempts == 1
    done = wait_job(client, job["id"], 240)
    assert done["state"] == "completed", done["error"]
    assert done["attempts"] == 2
    assert not pid_alive(worker["pid"])
    assert [w["pid"] for w in client.get("/workers").json()] != [worker["pid"]]
    staging = service.data_dir / "staging"
    assert not [p for p in staging.iterdir() if p.name.startswith(job["id"])]
    r = client.get(f"/jobs/{job['id']}/files/model.glb")
    import trimesh

    assert len(trimesh.load(io.BytesIO(r.content), file_type="glb", force="mesh").faces) > 0


def test_restart_keeps_queued_and_finished_jobs(service, client, textured):
    before = {j["id"]: j["state"] for j in client.get("/jobs").json()}
    service.stop()
    again = ServiceProcess(service.data_dir, token=TOKEN, workers=0)
    with again:
        with again.client() as c:
            queued = c.post("/jobs", json={"kind": "visibility",
                                           "scene_id": textured["good"]["scene_id"]}).json()
            after = {j["id"]: j["state"] for j in c.get("/jobs").json()}
            assert {k: after[k] for k in before} == before
            r = c.get(f"/jobs/{textured['good']['id']}/files/model.glb")
            assert r.status_code == 200 and r.content[:4] == b"glTF"
    third = ServiceProcess(service.data_dir, token=TOKEN, workers=0)
    with third:
        with third.client() as c:
            assert c.get(f"/jobs/{queued['id']}").json()["state"] == "queued"


def test_schemathesis_finds_no_server_error(sample_dir, tmp_path):
    """A bounded schemathesis run (tools/fuzz_service.py) against /openapi.json of a
    fresh server: every generated request gets a non-5xx answer."""
    import subprocess
    import sys
    from pathlib import Path

    schemathesis = pytest.importorskip("schemathesis")
    if int(schemathesis.__version__.split(".")[0]) < 4:
        pytest.skip(f"tools/fuzz_service.py needs schemathesis 4 (have {schemathesis.__version__})")
    tool = Path(__file__).resolve().parents[1] / "tools" / "fuzz_service.py"
    run = subprocess.run([sys.executable, str(tool), "--sample", str(sample_dir),
                          "--max-examples", "5", "--keep", str(tmp_path / "fuzz"),
                          "--seed", "1"], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout[-4000:] + run.stderr[-2000:]
    assert "Server error" not in run.stdout and " passed" in run.stdout
