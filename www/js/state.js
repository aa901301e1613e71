// Workspace and permalink: filled in once the core's workspace module lands.
import { jc } from "./wasm.js";
import { $ } from "./dom.js";

export class Workspace {
  constructor(app) {
    this.app = app;
  }
  changed() {}
  async start() {
    const name = jc.defaultPreset();
    $("preset").value = name;
    await this.app.load({ preset: name }, `built-in "${name}"`);
  }
  openFile() {}
}
