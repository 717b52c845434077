/**
 * The controllers a user can choose (page API setController, the GUI): 'oracle' (inverse
 * kinematics + inverse dynamics + muscle optimisation, thesis 3.3), 'none' (activations
 * as set) and 'dnn' (the trained networks, chapter 4), which is named but not available
 * yet. One check for every caller, with messages that name the bad value.
 */

/** Every controller name of the page API, available or not. */
export const CONTROLLER_CHOICES = ['oracle', 'none', 'dnn'] as const;
export type ControllerChoice = (typeof CONTROLLER_CHOICES)[number];
/** The ones that can run now (the Rust core's names). */
export const AVAILABLE_CONTROLLERS = ['oracle', 'none'] as const;
export type AvailableController = (typeof AVAILABLE_CONTROLLERS)[number];

/**
 * `value` if it names an available controller; otherwise an Error naming it — for 'dnn'
 * one that says it is not available yet and that `current` is kept.
 */
export function checkControllerChoice(value: unknown, current: AvailableController): AvailableController {
  if ((AVAILABLE_CONTROLLERS as readonly unknown[]).includes(value)) return value as AvailableController;
  if (value === 'dnn') {
    throw new Error(`Controller 'dnn' is not available yet (the trained networks come in a later release); keeping '${current}'.`);
  }
  const shown = typeof value === 'string' ? `'${value}'` : `${String(value)} (${typeof value})`;
  throw new Error(`Unknown controller ${shown}: expected one of ${CONTROLLER_CHOICES.map((c) => `'${c}'`).join(', ')}; keeping '${current}'.`);
}
