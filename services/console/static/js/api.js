// The only way the console talks to the service: the public API, with the key the user
// typed in. The key lives in sessionStorage (gone with the tab) and goes out as X-API-Key.

const KEY_ITEM = "ikg.apiKey";
const SCOPE_ITEM = "ikg.scope";

export class ApiError extends Error {
  constructor(status, problem) {
    super(problem?.detail || problem?.title || `HTTP ${status}`);
    this.status = status;
    this.title = problem?.title || `HTTP ${status}`;
    this.violations = Array.isArray(problem?.violations) ? problem.violations : [];
  }
}

export const session = {
  get key() {
    return sessionStorage.getItem(KEY_ITEM);
  },
  get scope() {
    return sessionStorage.getItem(SCOPE_ITEM);
  },
  get canWrite() {
    return sessionStorage.getItem(SCOPE_ITEM) === "write";
  },
  remember(key, scope) {
    sessionStorage.setItem(KEY_ITEM, key);
    sessionStorage.setItem(SCOPE_ITEM, scope);
  },
  forget() {
    sessionStorage.removeItem(KEY_ITEM);
    sessionStorage.removeItem(SCOPE_ITEM);
  },
};

// The API lives one level above /console/, wherever the service is mounted.
const ROOT = new URL("..", document.baseURI);

export function apiUrl(path, query) {
  const url = new URL(path.replace(/^\//, ""), ROOT);
  for (const [name, value] of Object.entries(query || {})) {
    if (value !== undefined && value !== null && value !== "") url.searchParams.set(name, value);
  }
  return url;
}

async function send(path, { method = "GET", body, query, key = session.key, signal } = {}) {
  const headers = { Accept: "application/json, application/problem+json, */*" };
  if (key) headers["X-API-Key"] = key;
  if (body !== undefined) headers["Content-Type"] = "application/json";
  const response = await fetch(apiUrl(path, query), {
    method,
    headers,
    body: body === undefined ? undefined : JSON.stringify(body),
    signal,
    cache: "no-store",
  });
  if (!response.ok) {
    let problem = null;
    try {
      problem = await response.json();
    } catch {
      problem = null;
    }
    const error = new ApiError(response.status, problem);
    if (response.status === 401 && key === session.key) {
      window.dispatchEvent(new CustomEvent("ikg:unauthorized", { detail: error }));
    }
    throw error;
  }
  return response;
}

export async function api(path, options) {
  return (await send(path, options)).json();
}

export async function apiBlob(path, options) {
  return (await send(path, options)).blob();
}

export async function whoami(key) {
  return api("/v1/whoami", { key });
}
