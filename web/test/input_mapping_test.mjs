// The page's input mapping without a browser: the dragged handle's spring force and the held
// keys' ramped 3-D mouse deflection.  node web/test/input_mapping_test.mjs
import assert from 'node:assert/strict';
import { draggedHandForce, KeyRamp, MAX_HAND_FORCE, RAMP_S, START_DEFLECTION, TELEOP_KEYS, COMMAND_KEYS } from '../page/input_mapping.js';

// Spring towards the handle, damped by the TCP's velocity, clipped to a person's pull.
assert.deepEqual(draggedHandForce([0.1, 0, 0], [0, 0, 0], [0, 0, 0]).map((f) => Math.round(f)), [30, 0, 0]);
assert.deepEqual(draggedHandForce([0, 0, 0], [0, 0, 0], [0, 0.5, 0]).map((f) => Math.round(f)), [0, -15, 0]);
const far = draggedHandForce([0, 0, 1], [0, 0, 0], [0, 0, 0]);
assert.ok(Math.abs(Math.hypot(...far) - MAX_HAND_FORCE) < 1e-9 && far[2] > 0);

// A pressed key starts above the method's dead-band (0.05) and ramps to full deflection.
const ramp = new KeyRamp();
assert.deepEqual(ramp.value(0), [0, 0, 0]);
ramp.press('a', 10);
assert.deepEqual(ramp.value(10), [0, START_DEFLECTION, 0]);
assert.ok(START_DEFLECTION > 0.05);
const half = ramp.value(10 + RAMP_S / 2)[1];
assert.ok(half > START_DEFLECTION && half < 1);
assert.deepEqual(ramp.value(10 + 2 * RAMP_S), [0, 1, 0]);
ramp.press('d', 10 + 2 * RAMP_S);           // opposite key on the same axis: they cancel
assert.equal(ramp.value(10 + 2 * RAMP_S)[1], 1 - START_DEFLECTION);
ramp.press('e', 12); ramp.press('w', 12);
ramp.value(100).forEach((u) => assert.ok(u >= -1 && u <= 1));
ramp.release('a'); ramp.release('d');
assert.deepEqual(ramp.value(100), [1, 0, 1]);
ramp.releaseAll();
assert.deepEqual(ramp.value(100), [0, 0, 0]);
ramp.press('z', 0);                        // not a teleop key
assert.deepEqual(ramp.value(1), [0, 0, 0]);

// Three axes, two signs each; the commands of the API.
assert.equal(Object.keys(TELEOP_KEYS).length, 6);
for (const axis of [0, 1, 2]) for (const sign of [1, -1])
  assert.equal(Object.values(TELEOP_KEYS).filter((s) => s[axis] === sign).length, 1);
assert.deepEqual(new Set(Object.values(COMMAND_KEYS)),
  new Set(['demonstrate', 'stop', 'train', 'run', 'pause', 'goal', 'reset', 'undo-last-round', 'save']));
console.log('input mapping: all checks passed');
