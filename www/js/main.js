// The playground's entry module: loads the engine, opens the experiment in
// the URL hash (or the default eq16), wires the views to the experiment and
// the time-sliced loop. Each view lives in its own module under views/ (the
// contract they share: views/README.md).
import init from '../pkg/nestedq.js';
import { compileEngine } from './engineModule.js';
import { $ } from './dom.js';
import { Experiment, EnginePanic, DEFAULT_PRESET, FLAT_PARAM } from './experiment.js';
import { Runner } from './loop.js';
import { Curves } from './curves.js';
import { tapTips } from './tapTips.js';
import { Message } from './views/message.js';
import { Panic } from './views/panic.js';
import { WorldView } from './views/world.js';
import { Controls } from './views/controls.js';
import { Share } from './views/share.js';
import { About } from './views/about.js';
import { RulesEditor } from './views/rules.js';
import { WorldEditor } from './views/worldEditor.js';
import { LearnerPanel } from './views/learner.js';
import { RewardPlot } from './views/rewardPlot.js';
import { Heatmap } from './views/heatmap.js';
import { SkillPlot } from './views/skillPlot.js';
import { BottomUp } from './views/bottomUp.js';
import { Structure } from './views/structure.js';
import { SkillDetail } from './views/skillDetail.js';
import { ExportImport } from './views/exportImport.js';
import { Captions } from './views/captions.js';
import { SeedsPanel } from './seeds/panel.js';
import { SeedReward } from './views/seedReward.js';
import { SeedSkill } from './views/seedSkill.js';
import { SeedNear } from './views/seedNear.js';
import { SeedShapes } from './views/seedShapes.js';
import { SeedTable } from './views/seedTable.js';

/** Analysis views refresh at most this often while playing. */
const ANALYSIS_MS = 500;

const message = new Message($('#message'));

/**
 * Runs a user's action `fn`, showing any error's message (which names the
 * field) on the page; an engine panic is the panic view's. When it succeeds,
 * an error left by an earlier action is cleared: it no longer describes the page.
 */
function report(fn) {
  return attempt(fn, true);
}

/** Renders a view like `report`, but leaves a standing error alone. */
function reportRender(fn) {
  return attempt(fn, false);
}

function attempt(fn, action) {
  try {
    const out = fn();
    if (action) message.resolved();
    return out;
  } catch (e) {
    if (!(e instanceof EnginePanic)) message.error(e.message ?? String(e));
    return undefined;
  }
}

/** The engine's module: this page's instance and every Seeds worker's. */
let engine;
try {
  engine = await compileEngine();
  await init({ module_or_path: engine });
} catch (e) {
  message.error(`The engine could not be loaded (${e.message}). Build it with "make wasm" and reload.`);
  throw e;
}

tapTips();
const exp = new Experiment();
new Panic($('#panic'), { experiment: exp, freeze: [$('main')] });
const runner = new Runner(exp);
const curves = new Curves();
const worldView = new WorldView($('#world'), { experiment: exp, curves, report });
const controls = new Controls($('#controls'), { experiment: exp, runner, report });
new Share($('#share'), { experiment: exp, message });
const about = new About($('#about'), { experiment: exp, runner, version: $('#engine-version') });
new ExportImport($('#export'), { experiment: exp, runner, report, message });
const rules = new RulesEditor($('#rules-editor'), { experiment: exp, report });
const worldEditor = new WorldEditor($('#world-editor'), { experiment: exp, report });
const paperWorld = exp.presetConfig(DEFAULT_PRESET).world;
const learner = new LearnerPanel($('#learner-panel'), { experiment: exp, report, paperWorld });
/** Views refreshed every ANALYSIS_MS: objects with render(). */
const detail = new SkillDetail($('#skill-detail'), { experiment: exp, report });
const structure = new Structure($('#structure'), { experiment: exp, onSelect: (u) => detail.show(u) });
detail.onSkill = (u) => structure.select(u);
const analysis = [
  { render: () => rules.render(false) }, // a new phase brings new rules
  new Captions(document.body, { experiment: exp, paperWorld }),
  learner.crystals,
  { render: () => worldEditor.refresh() },
  new RewardPlot($('#reward-plot'), { experiment: exp, curves }),
  structure,
  detail,
  new Heatmap($('#heatmap'), { experiment: exp }),
  new SkillPlot($('#skill-plot'), { experiment: exp }),
  new BottomUp($('#bottom-up'), { experiment: exp, report }),
];

// Many seeds at once, in Web Workers (seeds/); its views re-render from the panel.
const seeds = new SeedsPanel($('#seeds-panel'), { experiment: exp, report, reportRender, engine });
seeds.views = [
  new SeedReward($('#seeds-reward'), { seeds }),
  new SeedSkill($('#seeds-skill'), { seeds }),
  new SeedNear($('#seeds-near'), { seeds }),
  new SeedShapes($('#seeds-shapes-view'), { experiment: exp, seeds }),
  new SeedTable($('#seeds-rows'), { seeds, onOpen: (seed) => { seeds.open(seed); $('#h-world').scrollIntoView({ block: 'start' }); } }),
];

let dirty = true;
let analysisDirty = true;
let lastAnalysis = 0;

function refreshStatic() {
  controls.sync();
  dirty = true;
  analysisDirty = true;
}

// A new run, a reset or a flat twin started or dropped: the curves start over.
for (const ev of ['rebuild', 'reset', 'flat']) {
  exp.addEventListener(ev, () => {
    curves.reset(exp);
    refreshStatic();
  });
}
exp.addEventListener('config', refreshStatic);
// A new run (new grid size, learner kind, seed, link, snapshot, …) drops a
// pending "run N steps": its steps were meant for the run that is gone.
exp.addEventListener('rebuild', () => runner.cancel());
exp.addEventListener('placed', () => { dirty = true; analysisDirty = true; });
runner.addEventListener('advanced', () => {
  curves.sample(exp);
  dirty = true;
  analysisDirty = true;
});
runner.addEventListener('state', () => { dirty = true; analysisDirty = true; });
runner.addEventListener('frame', (ev) => {
  const now = ev.detail;
  const running = runner.playing || runner.busy;
  if (dirty) {
    worldView.render();
    about.render();
    dirty = false;
  }
  if (analysisDirty && (!running || now - lastAnalysis > ANALYSIS_MS)) {
    for (const v of analysis) reportRender(() => v.render());
    analysisDirty = false;
    lastAnalysis = now;
  }
});

/** Opens the experiment in the hash; a bad link says why and falls back to eq16. */
function openFromHash() {
  if (exp.panicked !== null) return;
  runner.pause();
  runner.cancel();
  const hash = location.hash;
  // A link with "compare with flat" on opens with the flat twin beside it.
  exp.wantFlat = hash.split('&').slice(1).includes(FLAT_PARAM.slice(1));
  if (hash.length > 1) {
    try {
      exp.loadLink(hash);
      message.resolved(); // e.g. an earlier link's "could not be opened"
      noteOtherEngine(exp.linkEngine);
      return;
    } catch (e) {
      message.error(`This link could not be opened: ${e.message}. Showing the default ${DEFAULT_PRESET} experiment instead.`);
    }
  }
  exp.loadPreset(DEFAULT_PRESET);
}

/** Says so when the link opened was made by another engine version (its run may differ). */
function noteOtherEngine(tag) {
  const mine = exp.engineVersion().tag;
  if (tag === null || tag === mine) return;
  message.note(`This link was made by engine ${tag}; this page runs ${mine}. The experiment is the same, but its run (and checksum) may differ from the one that was shared.`);
}

openFromHash();
// Pasting another link into the address bar opens it (replaceState, which
// the page uses to keep the hash current, does not fire this).
window.addEventListener('hashchange', openFromHash);

// Read-only hooks for the browser tests and the benchmark.
window.playground = { experiment: exp, runner, curves, seeds };
document.body.dataset.ready = '1';
