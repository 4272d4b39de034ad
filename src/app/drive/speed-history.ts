/**
 * What the drive HUD's strip chart shows: the sternum speed over the last `span` simulated seconds
 * (one sample per frame, in a fixed ring) and the switches in that window. DOM-free.
 */
export interface SpeedMarkLike {
  time: number;
  slot: string;
}

export class SpeedHistory {
  private readonly t: Float64Array;
  private readonly v: Float64Array;
  private head = 0;
  size = 0;

  constructor(
    readonly span = 20,
    readonly capacity = 2048,
  ) {
    this.t = new Float64Array(capacity);
    this.v = new Float64Array(capacity);
  }

  /** A sample; a clock that went backwards (a reset) starts afresh. */
  push(time: number, speed: number): void {
    if (this.size > 0 && time < this.newestTime) this.clear();
    if (this.size > 0 && time === this.newestTime) return; // paused: nothing new
    this.t[this.head] = time;
    this.v[this.head] = speed;
    this.head = (this.head + 1) % this.capacity;
    if (this.size < this.capacity) this.size++;
  }

  clear(): void {
    this.head = 0;
    this.size = 0;
  }

  get newestTime(): number {
    return this.size === 0 ? 0 : this.t[(this.head - 1 + this.capacity) % this.capacity]!;
  }

  /** Visits the samples within `span` of the newest, oldest first. */
  forEach(visit: (time: number, speed: number) => void): void {
    const newest = this.newestTime;
    for (let k = this.size - 1; k >= 0; k--) {
      const i = (this.head - 1 - k + 2 * this.capacity) % this.capacity;
      if (newest - this.t[i]! <= this.span) visit(this.t[i]!, this.v[i]!);
    }
  }

  /** Largest speed in the window (for the chart's scale). */
  max(): number {
    let m = 0;
    this.forEach((_, v) => {
      if (v > m) m = v;
    });
    return m;
  }
}
