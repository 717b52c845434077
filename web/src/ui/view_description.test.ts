import { describe, expect, it } from 'vitest';
import { describeView, DESCRIBE_PERIOD_MS, ViewDescription, viewFacts } from './view_description';

const FACTS = { scene: 'cannon', controller: 'oracle', paused: false, time: 3.04, ball: { distance: 2.26, speed: 8.04 }, phase: null };

describe('describeView', () => {
  it('says the scene, the controller, the state and the ball', () => {
    expect(describeView(FACTS)).toBe('The seated human, scene cannon, controller oracle, running at t = 3.0 s. A ball 2.3 m away flies at 8.0 m/s; the eyes follow it.');
    expect(describeView({ ...FACTS, paused: true, ball: { distance: 3.2, speed: 0 } })).toContain('paused');
    expect(describeView({ ...FACTS, ball: { distance: 3.2, speed: 0 } })).toContain('A ball rests 3.2 m away.');
    expect(describeView({ ...FACTS, ball: null, phase: 'The neck is switched off.' })).toBe('The seated human, scene cannon, controller oracle, running at t = 3.0 s. The neck is switched off.');
  });
});

describe('ViewDescription', () => {
  it('rewrites the text at most once a period', () => {
    const element = { textContent: '' } as HTMLElement;
    const description = new ViewDescription(element);
    let calls = 0;
    const facts = () => {
      calls++;
      return { ...FACTS, time: calls };
    };
    description.update(0, facts);
    description.update(DESCRIBE_PERIOD_MS / 2, facts);
    expect(calls).toBe(1);
    description.update(DESCRIBE_PERIOD_MS, facts);
    expect(calls).toBe(2);
    expect(element.textContent).toContain('t = 2.0 s');
  });
});

describe('viewFacts', () => {
  const app = { scene: 'cannon', controller: 'dnn', paused: false, phase: null };
  it('measures a flying ball from the chest and leaves out one resting on the floor', () => {
    const flying = viewFacts({ time: 1, ball: () => ({ pos: [0, 0.95, 2.15], vel: [0, 0, -8], radius: 0.1 }) }, app);
    expect(flying.ball).toEqual({ distance: 2, speed: 8 });
    const resting = viewFacts({ time: 1, ball: () => ({ pos: [0.5, 0.1, 3.2], vel: [0, 0, 0], radius: 0.1 }) }, app);
    expect(resting.ball).toBeNull();
  });
});
