const SLASH = 0x2f;
const PLUS = 0x2b;
const HASH = 0x23;

/**
 * MQTT 3.1.1 §4.7: `+` matches one level, `#` the rest. Level by level along both strings, with no split
 * and no substring: the broker asks this of every publish (its account's filters) and every client of every
 * message it receives (its handlers' filters), thousands of times a run.
 */
export function topicMatches(filter: string, topic: string): boolean {
  // most filters name one topic: equal strings are equal levels
  if (!filter.includes("+") && !filter.includes("#")) return filter === topic;
  let f = 0; // where the filter's level starts
  let t = 0; // where the topic's level starts; past its end once its levels are used up
  for (;;) {
    const fEnd = levelEnd(filter, f);
    const single = fEnd - f === 1;
    if (single && filter.charCodeAt(f) === HASH) return true;
    if (t > topic.length) return false;
    const tEnd = levelEnd(topic, t);
    if (!(single && filter.charCodeAt(f) === PLUS) && !sameLevel(filter, f, fEnd, topic, t, tEnd))
      return false;
    if (fEnd === filter.length) return tEnd === topic.length;
    f = fEnd + 1;
    t = tEnd + 1;
  }
}

/** Where the level that starts at `from` ends: the next `/`, or the string's end. */
function levelEnd(s: string, from: number): number {
  let i = from;
  while (i < s.length && s.charCodeAt(i) !== SLASH) i++;
  return i;
}

function sameLevel(a: string, aFrom: number, aEnd: number, b: string, bFrom: number, bEnd: number): boolean {
  if (aEnd - aFrom !== bEnd - bFrom) return false;
  for (let i = 0; i < aEnd - aFrom; i++)
    if (a.charCodeAt(aFrom + i) !== b.charCodeAt(bFrom + i)) return false;
  return true;
}
