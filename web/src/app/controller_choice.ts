/**
 * The controllers a user can choose (page API setController, the GUI): 'dnn' (the trained
 * networks, chapter 4, through the sensorimotor cycle), 'oracle' (inverse kinematics +
 * inverse dynamics + muscle optimisation, thesis 3.3) and 'none' (activations as set).
 * 'dnn' runs only once the networks have loaded. One check for every caller, with messages
 * that name the bad value.
 */
import { safeString } from '../sim/show_value';

/** Every controller name of the page API, in the GUI's order. */
export const CONTROLLER_CHOICES = ['dnn', 'oracle', 'none'] as const;
export type ControllerChoice = (typeof CONTROLLER_CHOICES)[number];
/** The controllers that can run (all of them; 'dnn' once the networks are loaded). */
export const AVAILABLE_CONTROLLERS = CONTROLLER_CHOICES;
export type AvailableController = ControllerChoice;

/**
 * `value` if it names a controller that can run now; otherwise an Error naming it. For
 * 'dnn' while `dnnUnavailable` gives a reason (networks loading, or the file that failed)
 * the Error says why and that `current` is kept.
 */
export function checkControllerChoice(value: unknown, current: ControllerChoice, dnnUnavailable: string | null = null): ControllerChoice {
  if (value === 'dnn' && dnnUnavailable !== null) {
    throw new Error(`Controller 'dnn' is not available: ${dnnUnavailable}; keeping '${current}'.`);
  }
  if ((CONTROLLER_CHOICES as readonly unknown[]).includes(value)) return value as ControllerChoice;
  const shown = typeof value === 'string' ? `'${value}'` : `${safeString(value)} (${typeof value})`;
  throw new Error(`Unknown controller ${shown}: expected one of ${CONTROLLER_CHOICES.map((c) => `'${c}'`).join(', ')}; keeping '${current}'.`);
}
