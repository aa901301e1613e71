// How long the page takes to redraw the whole branch diagram for one step of
// the elevator slider (issue "performance": "drag the elevator and the whole
// branch diagram ... redraws within a frame or two"), in the real page.
// Each step: the slider's input event, then the worker's sweep, the three
// plots replaced on the page, up to the start of the next animation frame
// (the one that paints them). The first `warmup` steps are not counted.

/** Median and 90th percentile (ms) of `steps` slider steps on the page at `url`. */
export async function measureLiveRedraw(context, url, { steps = 40, warmup = 8 } = {}) {
  const page = await context.newPage();
  try {
    await page.goto(url);
    await page.waitForFunction(() => document.body.dataset.firstDiagramMs && document.body.dataset.sim, null, { timeout: 60000 });
    await page.evaluate(() => document.getElementById("branch-panel").scrollIntoView());
    await page.waitForTimeout(1000); // the batch worker's start and the default time history
    const ms = await page.evaluate(
      async ({ steps, warmup }) => {
        const slider = document.getElementById("sw-de-slider");
        const views = window.jumpcalc.app.branch.views;
        const frame = () => new Promise((r) => requestAnimationFrame(() => r()));
        const out = [];
        for (let k = 0; k < steps + warmup; k++) {
          // a drag back and forth over 2..4 deg in 0.25 deg steps
          const i = k % 16;
          const de = 4 - 0.25 * (i < 8 ? i + 1 : 15 - i);
          const before = views.map((v) => v.svg);
          const t0 = performance.now();
          slider.value = String(de);
          slider.dispatchEvent(new Event("input", { bubbles: true }));
          while (views.some((v, j) => v.svg === before[j])) {
            if (performance.now() - t0 > 10000) throw new Error(`slider step ${k} (de = ${de} deg): the diagram was not redrawn within 10 s`);
            await new Promise((r) => setTimeout(r, 0));
          }
          await frame();
          if (k >= warmup) out.push(performance.now() - t0);
          await frame();
        }
        return out;
      },
      { steps, warmup },
    );
    const s = [...ms].sort((a, b) => a - b);
    return { median_ms: s[Math.floor(s.length / 2)], p90_ms: s[Math.floor(s.length * 0.9)], steps: s.length };
  } finally {
    await page.close();
  }
}
