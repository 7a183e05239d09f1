# Table 7: published counts of angular structural bondings (reference to compare against;
# never used to produce a count). The cells' contents are unreadable in the OCR copy except
# their first entries (recorded in `first_entries`, the b3-block first).
kind: published_counts
entries:
  - {id: table7-m2, table: 7, class: angular, mobility: 2, count: 12, source: Table 7}
  - {id: table7-m3, table: 7, class: angular, mobility: 3, count: 20, source: Table 7}
  - {id: table7-m4, table: 7, class: angular, mobility: 4, count: 32, source: Table 7}
  - {id: table7-m5, table: 7, class: angular, mobility: 5, count: 28, source: Table 7}
  - id: table7-columns
    table: 7
    class: angular
    mobility: null
    count: 92
    per_column: {a: 23, b: 23, c: 23, d: 23}
    first_entries: {a: "$$$-$$$$", b: "$$$-($$$$)", c: "($$$)-$$$$", d: "($$$)-($$$$)"}
    source: "Table 7 (column totals; per-column totals as decoded in docs/decoding.md)"
