#!/usr/bin/env node
// armkin reference oracle backed by the official MuJoCo WebAssembly build (npm mujoco-js).
// Reads one JSON request on stdin, writes one JSON object on stdout. See README.md for the protocol.
// On any failure: one line "error: <message>" on stderr, exit code 2.

import fs from 'node:fs';
import path from 'node:path';
import loadMujoco from 'mujoco-js';

class OracleError extends Error {}
const fail = (msg) => { throw new OracleError(msg); };
const now = () => performance.now();

// Everything MuJoCo prints (parse errors, warnings) goes here instead of our stdout,
// so stdout carries nothing but the response.
const printed = [];

// ---------------------------------------------------------------------------------------------
// Virtual file system: the wasm build has only MEMFS (no NODEFS), so the model's files are
// copied in. They are copied to the *same absolute path* they have on the host, so any relative
// path inside the MJCF (include, meshdir="../other/assets", ...) resolves exactly as it would on
// the host, and MuJoCo's error messages name real paths.

const SKIP_DIRS = new Set(['.git', 'node_modules']);
const MAX_FILES = 50000;
const MAX_BYTES = 2 ** 30;

function mirror(mj, hostPath, st) {
  const real = fs.realpathSync(hostPath);
  if (st.seen.has(real)) return;           // already copied (also breaks symlink loops)
  st.seen.add(real);
  const s = fs.statSync(hostPath);
  if (s.isDirectory()) {
    mj.FS.mkdirTree(hostPath);
    for (const name of fs.readdirSync(hostPath)) {
      if (!SKIP_DIRS.has(name)) mirror(mj, path.join(hostPath, name), st);
    }
  } else if (s.isFile()) {
    st.files += 1;
    st.bytes += s.size;
    if (st.files > MAX_FILES || st.bytes > MAX_BYTES) {
      fail(`model directory tree too large to copy into the wasm FS (> ${MAX_FILES} files or ` +
           `${MAX_BYTES} bytes); put the model in a directory of its own`);
    }
    mj.FS.mkdirTree(path.dirname(hostPath));
    mj.FS.writeFile(hostPath, fs.readFileSync(hostPath));
    if (hostPath.toLowerCase().endsWith('.xml')) st.xmls.push(hostPath);
  }
}

// Directories/files an MJCF points at that may lie outside the model's own tree: *dir attributes
// (meshdir, texturedir, assetdir) and <include file=...>. MuJoCo resolves these relative to the
// main model's directory; the including file's own directory is tried too, to be generous.
// Mesh/texture files referenced with "../" outside those dirs need "extra_dirs".
const REF_RE = /\b(?:meshdir|texturedir|assetdir)\s*=\s*"([^"]*)"|<include\b[^>]*?\bfile\s*=\s*"([^"]*)"/g;

function mirrorReferenced(mj, modelDir, st) {
  for (let i = 0; i < st.xmls.length; i++) {   // st.xmls grows as included files are copied
    const xml = st.xmls[i];
    const text = fs.readFileSync(xml, 'utf8');
    for (const mt of text.matchAll(REF_RE)) {
      const ref = mt[1] ?? mt[2];
      for (const base of new Set([modelDir, path.dirname(xml)])) {
        const p = path.resolve(base, ref);
        if (fs.existsSync(p)) mirror(mj, p, st);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Helpers for reading wasm-heap typed-array views into plain JSON arrays.

const list = (a) => Array.from(a);
// First k entries of each of n rows of a row-major array with row length `stride`.
function firstK(a, n, k) {
  const stride = n > 0 ? a.length / n : 0;
  const out = [];
  for (let i = 0; i < n; i++) for (let j = 0; j < k; j++) out.push(a[i * stride + j]);
  return out;
}
const slice = (a, start, len) => Array.from(a.subarray(start, start + len));

function numArray(v, len, what) {
  if (!Array.isArray(v) || v.length !== len || !v.every((x) => typeof x === 'number')) {
    fail(`${what} must be an array of ${len} numbers`);
  }
  return v;
}

// The error text of a C++ exception escaping the wasm (MuJoCo's mjCError / mjXError): the build
// does not catch them inside, they surface in JS as CppException. Both classes start with a
// char message[500], so the text is the NUL-terminated string at the exception pointer.
function cppExceptionText(mj, e) {
  let type = 'C++ exception';
  try { [type] = mj.getExceptionMessage(e.excPtr); } catch { /* keep default */ }
  const buf = new mj.DoubleBuffer(1);
  const heap = buf.GetView().buffer;        // any heap view's buffer is the whole wasm memory
  buf.delete();
  const bytes = new Uint8Array(heap, e.excPtr, 500);
  const end = bytes.indexOf(0);
  const text = new TextDecoder().decode(bytes.subarray(0, end < 0 ? 500 : end)).trim();
  return `${type}: ${text}`;
}

// ---------------------------------------------------------------------------------------------

async function main() {
  const timing = {};
  let t = now();

  let req;
  try {
    req = JSON.parse(fs.readFileSync(0, 'utf8'));
  } catch (e) {
    fail(`bad JSON request: ${e.message}`);
  }
  if (req === null || typeof req !== 'object' || Array.isArray(req)) fail('request must be a JSON object');
  if (typeof req.model !== 'string' || req.model === '') fail('"model" (path to an MJCF file) is required');
  const modelPath = path.resolve(req.model);
  if (!fs.existsSync(modelPath) || !fs.statSync(modelPath).isFile()) fail(`model file not found: ${modelPath}`);
  const extraDirs = req.extra_dirs ?? [];
  if (!Array.isArray(extraDirs)) fail('"extra_dirs" must be an array of paths');
  const siteName = req.site ?? null;
  const bodyName = req.body ?? null;
  if (siteName !== null && bodyName !== null) fail('give only one of "site" and "body"');
  const poses = req.poses ?? [];
  if (!Array.isArray(poses)) fail('"poses" must be an array of qpos arrays');
  const settle = req.settle ?? null;
  const runs = settle?.runs ?? [];
  if (settle !== null && !Array.isArray(runs)) fail('"settle.runs" must be an array');
  if (siteName === null && bodyName === null && (poses.length > 0 || runs.length > 0)) {
    fail('"poses" and "settle" need an end frame: give "site" or "body"');
  }

  const mj = await loadMujoco({ print: (s) => printed.push(s), printErr: (s) => printed.push(s) });
  timing.load_wasm = now() - t; t = now();

  // Copy the model's directory tree, anything it references, and the extra dirs.
  const modelDir = path.dirname(modelPath);
  const st = { seen: new Set(), files: 0, bytes: 0, xmls: [] };
  mirror(mj, modelDir, st);
  for (const d of extraDirs) {
    if (typeof d !== 'string' || !fs.existsSync(d)) fail(`extra_dirs entry not found: ${d}`);
    mirror(mj, path.resolve(d), st);
  }
  mirrorReferenced(mj, modelDir, st);
  timing.copy_files = now() - t; t = now();

  let m;
  printed.length = 0;
  try {
    m = mj.MjModel.loadFromXML(modelPath);
  } catch (e) {
    if (e instanceof OracleError) throw e;
    fail(`MuJoCo rejected the model: ${e?.excPtr !== undefined ? cppExceptionText(mj, e) : e}`);
  }
  // File-open / parse failures come back as null with the reason printed ("Loading error: ...").
  if (!m) fail(`MuJoCo rejected the model: ${printed.join(' ').trim() || 'unknown error'}`);
  const warnings = printed.filter((s) => s.trim() !== '').map((s) => `load: ${s}`);
  printed.length = 0;
  const d = new mj.MjData(m);
  timing.load_model = now() - t; t = now();

  const OBJ = mj.mjtObj;
  // Names are read from m.names directly: mj_id2name returns garbage (not "") for unnamed objects.
  const namesBuf = new Uint8Array(m.names.buffer, m.names.byteOffset, m.names.length);
  const nameAt = (adr) => {
    const end = namesBuf.indexOf(0, adr);
    return new TextDecoder().decode(namesBuf.subarray(adr, end < 0 ? namesBuf.length : end));
  };
  const names = (adrs) => Array.from(adrs, nameAt);
  const { nq, nv, nu, nbody } = m;

  const model = {
    nq, nv, nu, nbody, njnt: m.njnt, nsite: m.nsite, ngeom: m.ngeom,
    body_names: names(m.name_bodyadr),
    jnt_names: names(m.name_jntadr),
    site_names: names(m.name_siteadr),
    geom_names: names(m.name_geomadr),
    actuator_names: names(m.name_actuatoradr),
    body_parentid: list(m.body_parentid), body_jntadr: list(m.body_jntadr),
    body_jntnum: list(m.body_jntnum), body_pos: list(m.body_pos), body_quat: list(m.body_quat),
    jnt_type: list(m.jnt_type), jnt_bodyid: list(m.jnt_bodyid), jnt_qposadr: list(m.jnt_qposadr),
    jnt_dofadr: list(m.jnt_dofadr), jnt_axis: list(m.jnt_axis), jnt_pos: list(m.jnt_pos),
    jnt_limited: list(m.jnt_limited), jnt_range: list(m.jnt_range),
    qpos0: list(m.qpos0),
    site_bodyid: list(m.site_bodyid), site_pos: list(m.site_pos), site_quat: list(m.site_quat),
    geom_type: list(m.geom_type), geom_bodyid: list(m.geom_bodyid), geom_contype: list(m.geom_contype),
    geom_conaffinity: list(m.geom_conaffinity), geom_size: list(m.geom_size), geom_pos: list(m.geom_pos),
    geom_quat: list(m.geom_quat), geom_rbound: list(m.geom_rbound),
    actuator_trntype: list(m.actuator_trntype), actuator_trnid: list(m.actuator_trnid),
    actuator_gainprm: firstK(m.actuator_gainprm, nu, 3),
    actuator_biasprm: firstK(m.actuator_biasprm, nu, 3),
    opt_timestep: m.opt.timestep,
  };

  // End frame: a site, or a body's frame (xpos/xmat, not its center of mass).
  let endType = null, endId = -1;
  if (siteName !== null) {
    endType = OBJ.mjOBJ_SITE;
    endId = mj.mj_name2id(m, endType.value, String(siteName));
    if (endId < 0) fail(`unknown site: ${siteName}`);
  } else if (bodyName !== null) {
    endType = OBJ.mjOBJ_BODY;
    endId = mj.mj_name2id(m, endType.value, String(bodyName));
    if (endId < 0) fail(`unknown body: ${bodyName}`);
  }
  const isSite = endType === OBJ.mjOBJ_SITE;
  const endPos = () => (isSite ? slice(d.site_xpos, 3 * endId, 3) : slice(d.xpos, 3 * endId, 3));
  const endMat = () => (isSite ? slice(d.site_xmat, 9 * endId, 9) : slice(d.xmat, 9 * endId, 9));

  // Output arrays for mj_jac*: plain JS arrays are copied *into* the wasm call and the results
  // are lost, so use heap-backed DoubleBuffers and read them back through GetView().
  const jacp = new mj.DoubleBuffer(3 * nv);
  const jacr = new mj.DoubleBuffer(3 * nv);
  const vel6 = new mj.DoubleBuffer(6);

  // MuJoCo's runtime warnings are counters in d.warning, not printed: collect the nonzero ones.
  // MuJoCo also prints the first occurrence ("WARNING: <text> Time = ..."): skip those duplicates.
  function collectWarnings(phase) {
    const texts = [];
    for (let i = 0; i < d.warning.size(); i++) {
      const w = d.warning.get(i);
      if (w.number > 0) {
        texts.push(mj.mju_warningText(i, w.lastinfo));
        warnings.push(`${phase}: ${texts.at(-1)} (x${w.number})`);
      }
      w.delete();
    }
    for (const s of printed) {
      if (s.trim() !== '' && !texts.some((t) => s.startsWith(`WARNING: ${t}`))) warnings.push(`${phase}: ${s}`);
    }
    printed.length = 0;
  }

  // --- poses: pure kinematics -----------------------------------------------------------------
  const poseOut = [];
  poses.forEach((q, k) => {
    d.qpos.set(numArray(q, nq, `poses[${k}]`));
    mj.mj_kinematics(m, d);
    mj.mj_comPos(m, d);     // mj_jac* read cdof and subtree_com, which mj_comPos computes
    if (isSite) mj.mj_jacSite(m, d, jacp, jacr, endId);
    else mj.mj_jacBody(m, d, jacp, jacr, endId);
    poseOut.push({
      site_xpos: endPos(), site_xmat: endMat(),
      xpos: list(d.xpos), xmat: list(d.xmat),
      xanchor: list(d.xanchor), xaxis: list(d.xaxis),
      jacp: list(jacp.GetView()), jacr: list(jacr.GetView()),
    });
  });
  if (poses.length > 0) collectWarnings('poses');
  timing.poses = now() - t; t = now();

  // --- settle: dynamic simulation -------------------------------------------------------------
  let settleOut;
  if (settle !== null) {
    settleOut = [];
    const go = settle.gain_override;
    if (go != null) {
      // Stiffer position servos: gain kp, bias (0, -kp, kv kept). Changes the model for all runs.
      if (!Array.isArray(go.actuator_ids) || typeof go.kp !== 'number') {
        fail('"gain_override" needs "actuator_ids" (array) and "kp" (number)');
      }
      const gs = m.actuator_gainprm.length / nu, bs = m.actuator_biasprm.length / nu;
      for (const id of go.actuator_ids) {
        if (!Number.isInteger(id) || id < 0 || id >= nu) fail(`gain_override: bad actuator id ${id}`);
        m.actuator_gainprm[id * gs + 0] = go.kp;
        m.actuator_biasprm[id * bs + 1] = -go.kp;
      }
    }
    let floorId = -1;
    if (settle.floor_geom != null) {
      floorId = mj.mj_name2id(m, OBJ.mjOBJ_GEOM.value, String(settle.floor_geom));
      if (floorId < 0) fail(`unknown geom: ${settle.floor_geom}`);
    }
    const gravityComp = settle.gravity_comp === true;

    // Gravity compensation: before every mj_step, at the current qpos,
    //   qfrc_applied = -sum_b J_com(b)^T * body_mass[b] * opt.gravity
    // i.e. the gravity part of qfrc_bias (what MuJoCo's own body gravcomp=1 computes), without
    // the Coriolis/centrifugal part. It is applied directly, so actuator force limits do not cap it.
    function applyGravityComp() {
      mj.mj_kinematics(m, d);
      mj.mj_comPos(m, d);
      const f = new Float64Array(nv);
      const g = list(m.opt.gravity);
      const mass = list(m.body_mass);
      for (let b = 1; b < nbody; b++) {
        if (mass[b] === 0) continue;
        mj.mj_jacBodyCom(m, d, jacp, jacr, b);
        const J = jacp.GetView();
        for (let k = 0; k < nv; k++) {
          f[k] -= mass[b] * (g[0] * J[k] + g[1] * J[nv + k] + g[2] * J[2 * nv + k]);
        }
      }
      d.qfrc_applied.set(f);
    }

    runs.forEach((run, r) => {
      if (run === null || typeof run !== 'object') fail(`settle.runs[${r}] must be an object`);
      const steps = run.steps ?? 0;
      if (!Number.isInteger(steps) || steps < 0) fail(`settle.runs[${r}].steps must be a non-negative integer`);
      mj.mj_resetData(m, d);
      if (run.qpos != null) d.qpos.set(numArray(run.qpos, nq, `settle.runs[${r}].qpos`));
      mj.mj_forward(m, d);
      if (run.ctrl != null) d.ctrl.set(numArray(run.ctrl, nu, `settle.runs[${r}].ctrl`));
      for (let s = 0; s < steps; s++) {
        if (gravityComp) applyGravityComp();
        mj.mj_step(m, d);
      }
      // mj_step leaves derived quantities (xpos, cvel, contacts) at the pre-integration state:
      // recompute them for the final qpos/qvel so everything reported refers to one state.
      mj.mj_forward(m, d);

      mj.mj_objectVelocity(m, d, endType.value, endId, vel6, 0);  // [rot; lin], world frame
      const v = vel6.GetView();
      let floorContact = null;
      let floorContacts = 0, floorDeepest = 0, selfContacts = 0;
      const geomBody = m.geom_bodyid, rootId = m.body_rootid;
      for (let i = 0; i < d.ncon; i++) {
        const c = d.contact.get(i);
        // exclude == 0: an active contact (not merely within the margin/gap)
        if (c.exclude === 0) {
          const b1 = geomBody[c.geom1], b2 = geomBody[c.geom2];
          // Self contact: two geoms of one kinematic tree (same root body), neither on the world.
          if (b1 !== 0 && b2 !== 0 && rootId[b1] === rootId[b2]) selfContacts += 1;
          const other = c.geom1 === floorId ? c.geom2 : c.geom2 === floorId ? c.geom1 : -1;
          if (floorId >= 0 && other >= 0 && geomBody[other] !== 0) {
            floorContacts += 1;
            floorDeepest = Math.min(floorDeepest, c.dist);
          }
        }
        c.delete();
      }
      if (floorId >= 0) floorContact = floorContacts > 0;
      settleOut.push({
        site_xpos: endPos(),
        site_speed: Math.hypot(v[3], v[4], v[5]),
        floor_contact: floorContact,
        floor_contacts: floorContacts,
        floor_deepest: floorDeepest,
        self_contacts: selfContacts,
        qpos: list(d.qpos),
        qvel: list(d.qvel),
        ncon: d.ncon,
        time: d.time,
      });
      collectWarnings(`settle run ${r}`);
    });
  }
  timing.settle = now() - t;

  const out = { mujoco_version: mj.mj_versionString(), model, poses: poseOut };
  if (settleOut !== undefined) out.settle = settleOut;
  out.warnings = warnings;
  out.timing_ms = timing;
  process.stdout.write(JSON.stringify(out) + '\n');

  jacp.delete(); jacr.delete(); vel6.delete(); d.delete(); m.delete();
}

main().catch((e) => {
  const msg = e instanceof OracleError ? e.message : `internal: ${e?.stack ?? e}`;
  process.stderr.write(`error: ${String(msg).replace(/\s*\n\s*/g, ' | ')}\n`);
  process.exit(2);
});
