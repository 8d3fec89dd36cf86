// How the person's mouse and keys become session inputs (unit-tested in tests/teach, with node):
//  * a dragged handle pulls the TCP as a hand would: a spring-damper from the handle to the TCP,
//    clipped to what a person pulls with (the scripted teacher's hand: 300 N/m, 30 Ns/m, 60 N);
//  * a held key ramps its axis of the 3-D mouse deflection u from just above the method's
//    dead-band (0.05) to full deflection in RAMP_S, as pushing a SpaceNavigator further does.
export const HAND_STIFFNESS = 300, HAND_DAMPING = 30, MAX_HAND_FORCE = 60;
export const START_DEFLECTION = 0.15, RAMP_S = 0.6;

// Key → the sign of u per axis (x, y, z in the robot's base frame).
export const TELEOP_KEYS = {
  w: [1, 0, 0], s: [-1, 0, 0], a: [0, 1, 0], d: [0, -1, 0], e: [0, 0, 1], q: [0, 0, -1],
};
export const COMMAND_KEYS = {
  k: 'demonstrate', x: 'stop', t: 'train', r: 'run', ' ': 'pause', g: 'goal', o: 'reset',
  u: 'undo-last-round', p: 'save',
};

export function draggedHandForce(handle, tcp, velocity) {
  const f = [0, 1, 2].map((i) => HAND_STIFFNESS * (handle[i] - tcp[i]) - HAND_DAMPING * velocity[i]);
  const n = Math.hypot(...f);
  return n > MAX_HAND_FORCE ? f.map((x) => x * MAX_HAND_FORCE / n) : f;
}

export class KeyRamp {
  constructor() { this.held = new Map(); }
  press(key, t) { if (TELEOP_KEYS[key] && !this.held.has(key)) this.held.set(key, t); }
  release(key) { this.held.delete(key); }
  releaseAll() { this.held.clear(); }
  // u at time t: each held key adds its ramped deflection to its axis; every component in [-1, 1].
  value(t) {
    const u = [0, 0, 0];
    for (const [key, since] of this.held) {
      const m = Math.min(1, START_DEFLECTION + (1 - START_DEFLECTION) * (t - since) / RAMP_S);
      TELEOP_KEYS[key].forEach((s, i) => { u[i] += s * m; });
    }
    return u.map((x) => Math.max(-1, Math.min(1, Math.round(x * 1000) / 1000)));
  }
}
