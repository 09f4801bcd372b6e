// Thin wrappers over the editor's JSON API (the same one /openapi.json describes).

// The server's access token: `motionsynth serve` prints the page's address with it (/?token=...). The page keeps
// it for the tab (a reload, or a visit to /docs and back, still has it) and sends it with every API call.
const TOKEN_KEY = 'motionsynth-token';

function readToken() {
  const fromUrl = new URLSearchParams(window.location.search).get('token');
  try {
    if (fromUrl) sessionStorage.setItem(TOKEN_KEY, fromUrl);
    return fromUrl || sessionStorage.getItem(TOKEN_KEY);
  } catch {
    return fromUrl; // storage refused (a private window's settings): the address still has it
  }
}

const token = readToken();

export class ApiError extends Error {
  constructor(status, detail) {
    super(detail);
    this.status = status;
  }
}

async function call(method, url, body, isForm = false) {
  const init = { method, headers: token ? { Authorization: `Bearer ${token}` } : {} };
  if (body !== undefined) {
    if (isForm) {
      init.body = body;
    } else {
      init.body = JSON.stringify(body);
      init.headers['Content-Type'] = 'application/json';
    }
  }
  const res = await fetch(url, init);
  if (res.status === 204) return null;
  let data = null;
  const text = await res.text();
  try {
    data = text ? JSON.parse(text) : null;
  } catch {
    data = { detail: text };
  }
  if (!res.ok) {
    const detail = data && typeof data.detail === 'string' ? data.detail : `${res.status} ${res.statusText}`;
    throw new ApiError(res.status, detail);
  }
  return data;
}

export const api = {
  info: () => call('GET', '/api/info'),
  demos: () => call('GET', '/api/demos'),
  openDemo: (demoId) => call('POST', '/api/demos/open', { demo_id: demoId }),
  upload(file) {
    const form = new FormData();
    form.append('file', file, file.name);
    return call('POST', '/api/motions', form, true);
  },
  motion: (id) => call('GET', `/api/motions/${encodeURIComponent(id)}`),
  mask: (motionId, spec, seed) => call('POST', '/api/masks', { motion_id: motionId, spec, seed: seed ?? null }),
  createJob: (request) => call('POST', '/api/jobs', request),
  job: (id) => call('GET', `/api/jobs/${encodeURIComponent(id)}`),
  cancelJob: (id) => call('DELETE', `/api/jobs/${encodeURIComponent(id)}`),
  bvhFit: (id) => call('GET', `/api/motions/${encodeURIComponent(id)}/bvh-fit`),
  // A plain link cannot send a header: the token goes in its query.
  downloadUrl: (id, format) => `/api/motions/${encodeURIComponent(id)}/download?format=${format}` +
    (token ? `&token=${encodeURIComponent(token)}` : ''),
};

/** A motion from GET /api/motions/{id}, with positions flattened into a Float32Array (T * J * 3). */
export function toMotion(frames) {
  const T = frames.frames;
  const J = frames.joints;
  const positions = new Float32Array(T * J * 3);
  let k = 0;
  for (const frame of frames.positions) {
    for (const p of frame) {
      positions[k++] = p[0];
      positions[k++] = p[1];
      positions[k++] = p[2];
    }
  }
  return {
    id: frames.id,
    name: frames.name,
    origin: frames.origin,
    T,
    J,
    fps: frames.fps,
    labels: frames.labels || {},
    jointNames: frames.skeleton_info.joint_names,
    parents: frames.skeleton_info.parents,
    parts: frames.skeleton_info.parts,
    skeleton: frames.skeleton,
    positions,
    mask: frames.mask ? rowsToMask(frames.mask, J) : null,
    models: frames.models || [], // the server's models that take this skeleton
    modelMessage: frames.model_message || null, // when none does: what they want
  };
}

/** '0'/'1' strings, one per frame -> Uint8Array (T * J), 1 = given. */
export function rowsToMask(rows, J) {
  const mask = new Uint8Array(rows.length * J);
  rows.forEach((row, t) => {
    for (let j = 0; j < J; j++) mask[t * J + j] = row.charCodeAt(j) === 49 ? 1 : 0;
  });
  return mask;
}

/** Uint8Array (T * J) -> nested booleans for POST /api/jobs. */
export function maskToArray(mask, T, J) {
  const out = new Array(T);
  for (let t = 0; t < T; t++) {
    const row = new Array(J);
    for (let j = 0; j < J; j++) row[j] = mask[t * J + j] === 1;
    out[t] = row;
  }
  return out;
}
