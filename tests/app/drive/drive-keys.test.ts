import { describe, expect, it } from 'vitest';
import { DRIVE_LEGEND, driveActionFor } from '../../../src/app/drive/drive-keys';

describe('drive keys', () => {
  it('maps the arrows, space and R to actions and ignores other keys', () => {
    expect(driveActionFor('ArrowUp')).toBe('walk');
    expect(driveActionFor('ArrowDown')).toBe('stand');
    expect(driveActionFor(' ')).toBe('stand');
    expect(driveActionFor('r')).toBe('reset');
    expect(driveActionFor('R')).toBe('reset');
    expect(driveActionFor('ArrowLeft')).toBe('turn-left');
    expect(driveActionFor('ArrowRight')).toBe('turn-right');
    for (const k of ['a', 'Enter', 'Escape', 'w', '']) expect(driveActionFor(k)).toBeNull();
  });

  it('the legend names every action the keys have', () => {
    const text = DRIVE_LEGEND.map(([k, v]) => `${k} ${v}`).join(' ');
    for (const word of ['walk', 'stand', 'reset', 'turn']) expect(text).toContain(word);
  });
});
