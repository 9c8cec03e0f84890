// The engine's compiled WebAssembly.Module, compiled once from the file the
// page loads: the page instantiates it (main.js) and hands the same Module to
// every Seeds worker, so no worker compiles the engine again and each starts
// on the code the page's instance has already tiered up.

/** Compiles pkg/nestedq_bg.wasm (streaming where the server sends the wasm MIME type). */
export async function compileEngine() {
  const url = new URL('../pkg/nestedq_bg.wasm', import.meta.url);
  try {
    return await WebAssembly.compileStreaming(fetch(url));
  } catch {
    return WebAssembly.compile(await (await fetch(url)).arrayBuffer()); // a server without the wasm MIME type
  }
}
