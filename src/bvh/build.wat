;; glmx/bvh's builder on wasm SIMD: src/bvh/build.ts's binary tree by binned SAH (buildBinary,
;; splitSAH, sweepAxis, partition, medianSplit), operation for operation, so that it makes the
;; same tree, bit for bit, as the JavaScript path:
;; - boxes grow by f32x4.pmin / pmax (b < a ? b : a), build.ts's conditional expressions, ties
;;   (−0 against +0) included;
;; - bin numbers, the sweeps' areas and costs in float64, in build.ts's order (wasm's f64
;;   arithmetic is IEEE's, without fused operations).
;; Only the four loops over items (bounds, binning on one or three axes, partition) are SIMD:
;; each item's minimum and maximum are one f32x4 each.
;;
;; Module fields only (scripts/build-bvh-wasm.mjs). The memory is one build's, made by
;; src/bvh/build.ts (byte addresses):
;;   0     the bins: 48 boxes (three axes of 16), 32 bytes each (minimum, maximum: f32x4)
;;   1536  their item counts (i32)
;;   1728  one sweep's areas from the right (16 f64)
;;   2048  the stack of nodes to split, 16 bytes each (node, first item, end, depth: i32)
;;   8192  the items (build.ts's ItemBounds: 32 bytes each, [min xyz, item, max xyz, 0]), then
;;         the binary tree: the nodes' boxes (32 bytes each), left, right, start, count (i32)
;; Constants as build.ts: BINS 16, ONE_AXIS_FROM 128, MAX_DEPTH 48.

  (global $bItems (mut i32) (i32.const 0))
  (global $bBounds (mut i32) (i32.const 0))
  (global $bLeft (mut i32) (i32.const 0))
  (global $bRight (mut i32) (i32.const 0))
  (global $bStart (mut i32) (i32.const 0))
  (global $bCount (mut i32) (i32.const 0))
  (global $bSize (mut i32) (i32.const 0))
  (global $bSweepSplit (mut i32) (i32.const -1))

  ;; Writes binary node `node`'s box (lane 3 of each bound 0, as build.ts leaves it).
  (func $bStoreBox (param $node i32) (param $lo v128) (param $hi v128)
    (local $q i32)
    (local.set $q (i32.add (global.get $bBounds) (i32.shl (local.get $node) (i32.const 5))))
    (v128.store (local.get $q) (f32x4.replace_lane 3 (local.get $lo) (f32.const 0)))
    (v128.store offset=16 (local.get $q) (f32x4.replace_lane 3 (local.get $hi) (f32.const 0))))

  ;; build.ts's rangeBounds: the box of items [s, e) into node `node`.
  (func $bRangeBounds (param $s i32) (param $e i32) (param $node i32)
    (local $p i32) (local $end i32) (local $lo v128) (local $hi v128)
    (local.set $lo (f32x4.splat (f32.const inf)))
    (local.set $hi (f32x4.splat (f32.const -inf)))
    (local.set $p (i32.add (global.get $bItems) (i32.shl (local.get $s) (i32.const 5))))
    (local.set $end (i32.add (global.get $bItems) (i32.shl (local.get $e) (i32.const 5))))
    (block $done
      (loop $next
        (br_if $done (i32.ge_u (local.get $p) (local.get $end)))
        (local.set $lo (f32x4.pmin (local.get $lo) (v128.load (local.get $p))))
        (local.set $hi (f32x4.pmax (local.get $hi) (v128.load offset=16 (local.get $p))))
        (local.set $p (i32.add (local.get $p) (i32.const 32)))
        (br $next)))
    (call $bStoreBox (local.get $node) (local.get $lo) (local.get $hi)))

  ;; build.ts's medianSplit: [s, e) at its middle, both children's boxes; the first of the right.
  (func $bMedianSplit (param $s i32) (param $e i32) (result i32)
    (local $m i32)
    (local.set $m (i32.add (local.get $s) (i32.shr_s (i32.sub (local.get $e) (local.get $s)) (i32.const 1))))
    (call $bRangeBounds (local.get $s) (local.get $m) (global.get $bSize))
    (call $bRangeBounds (local.get $m) (local.get $e) (i32.add (global.get $bSize) (i32.const 1)))
    (local.get $m))

  ;; build.ts's bin of the item at byte address p on one axis (a4 = 4 · axis):
  ;; Math.min(last, (min + max − lo2) · scale) | 0, where NaN gives 0 (never below 0 here).
  (func $bBinOf (param $p i32) (param $a4 i32) (param $lo2 f64) (param $scale f64) (param $last f64) (result i32)
    (local $q i32) (local $v f64)
    (local.set $q (i32.add (local.get $p) (local.get $a4)))
    (local.set $v
      (f64.mul
        (f64.sub
          (f64.add (f64.promote_f32 (f32.load (local.get $q))) (f64.promote_f32 (f32.load offset=16 (local.get $q))))
          (local.get $lo2))
        (local.get $scale)))
    ;; last < v ? last : v, then v < 0 ? 0 : v (NaN stays, and truncates to 0)
    (local.set $v (select (local.get $last) (local.get $v) (f64.lt (local.get $last) (local.get $v))))
    (i32.trunc_sat_f64_s (select (f64.const 0) (local.get $v) (f64.lt (local.get $v) (f64.const 0)))))

  ;; build.ts's binItems1: items [s, e) into the bins of one axis.
  (func $bBin1 (param $s i32) (param $e i32) (param $axis i32) (param $lo2 f64) (param $scale f64) (param $last f64)
    (local $p i32) (local $end i32) (local $a4 i32) (local $base i32) (local $q i32) (local $c i32) (local $v f64)
    (local.set $a4 (i32.shl (local.get $axis) (i32.const 2)))
    (local.set $base (i32.shl (local.get $axis) (i32.const 4)))
    (local.set $p (i32.add (global.get $bItems) (i32.shl (local.get $s) (i32.const 5))))
    (local.set $end (i32.add (global.get $bItems) (i32.shl (local.get $e) (i32.const 5))))
    (block $done
      (loop $next
        (br_if $done (i32.ge_u (local.get $p) (local.get $end)))
        (local.set $q (i32.add (local.get $p) (local.get $a4)))
        (local.set $v
          (f64.mul
            (f64.sub
              (f64.add (f64.promote_f32 (f32.load (local.get $q))) (f64.promote_f32 (f32.load offset=16 (local.get $q))))
              (local.get $lo2))
            (local.get $scale)))
        ;; as $bBinOf
        (local.set $v (select (local.get $last) (local.get $v) (f64.lt (local.get $last) (local.get $v))))
        (local.set $c
          (i32.add (local.get $base)
            (i32.trunc_sat_f64_s (select (f64.const 0) (local.get $v) (f64.lt (local.get $v) (f64.const 0))))))
        (local.set $q (i32.shl (local.get $c) (i32.const 5)))
        (v128.store (local.get $q) (f32x4.pmin (v128.load (local.get $q)) (v128.load (local.get $p))))
        (v128.store offset=16 (local.get $q)
          (f32x4.pmax (v128.load offset=16 (local.get $q)) (v128.load offset=16 (local.get $p))))
        (local.set $q (i32.shl (local.get $c) (i32.const 2)))
        (i32.store offset=1536 (local.get $q) (i32.add (i32.load offset=1536 (local.get $q)) (i32.const 1)))
        (local.set $p (i32.add (local.get $p) (i32.const 32)))
        (br $next))))

  ;; build.ts's binItems3: items [s, e) into the bins of all three axes (the bins of x and y by
  ;; float64x2, of z by float64, each as $bBinOf).
  (func $bBin3 (param $s i32) (param $e i32)
    (param $lx f64) (param $ly f64) (param $lz f64) (param $sx f64) (param $sy f64) (param $sz f64) (param $last f64)
    (local $p i32) (local $end i32) (local $lo v128) (local $hi v128) (local $lxy v128) (local $sxy v128)
    (local $lastxy v128) (local $b v128) (local $q i32)
    (local.set $lxy (f64x2.replace_lane 1 (f64x2.splat (local.get $lx)) (local.get $ly)))
    (local.set $sxy (f64x2.replace_lane 1 (f64x2.splat (local.get $sx)) (local.get $sy)))
    (local.set $lastxy (f64x2.splat (local.get $last)))
    (local.set $p (i32.add (global.get $bItems) (i32.shl (local.get $s) (i32.const 5))))
    (local.set $end (i32.add (global.get $bItems) (i32.shl (local.get $e) (i32.const 5))))
    (block $done
      (loop $next
        (br_if $done (i32.ge_u (local.get $p) (local.get $end)))
        (local.set $lo (v128.load (local.get $p)))
        (local.set $hi (v128.load offset=16 (local.get $p)))
        ;; pmin(v, last) then pmax(·, 0) keep NaN, which truncates to 0: Math.min(last, v) | 0
        (local.set $b
          (i32x4.trunc_sat_f64x2_s_zero
            (f64x2.pmax
              (f64x2.pmin
                (f64x2.mul
                  (f64x2.sub
                    (f64x2.add (f64x2.promote_low_f32x4 (local.get $lo)) (f64x2.promote_low_f32x4 (local.get $hi)))
                    (local.get $lxy))
                  (local.get $sxy))
                (local.get $lastxy))
              (f64x2.splat (f64.const 0)))))
        (local.set $q (i32.shl (i32x4.extract_lane 0 (local.get $b)) (i32.const 5)))
        (v128.store (local.get $q) (f32x4.pmin (v128.load (local.get $q)) (local.get $lo)))
        (v128.store offset=16 (local.get $q) (f32x4.pmax (v128.load offset=16 (local.get $q)) (local.get $hi)))
        (local.set $q (i32.shr_u (local.get $q) (i32.const 3)))
        (i32.store offset=1536 (local.get $q) (i32.add (i32.load offset=1536 (local.get $q)) (i32.const 1)))
        (local.set $q (i32.shl (i32.add (i32.const 16) (i32x4.extract_lane 1 (local.get $b))) (i32.const 5)))
        (v128.store (local.get $q) (f32x4.pmin (v128.load (local.get $q)) (local.get $lo)))
        (v128.store offset=16 (local.get $q) (f32x4.pmax (v128.load offset=16 (local.get $q)) (local.get $hi)))
        (local.set $q (i32.shr_u (local.get $q) (i32.const 3)))
        (i32.store offset=1536 (local.get $q) (i32.add (i32.load offset=1536 (local.get $q)) (i32.const 1)))
        (local.set $q
          (i32.shl
            (i32.add (i32.const 32)
              (call $bBinOf (local.get $p) (i32.const 8) (local.get $lz) (local.get $sz) (local.get $last)))
            (i32.const 5)))
        (v128.store (local.get $q) (f32x4.pmin (v128.load (local.get $q)) (local.get $lo)))
        (v128.store offset=16 (local.get $q) (f32x4.pmax (v128.load offset=16 (local.get $q)) (local.get $hi)))
        (local.set $q (i32.shr_u (local.get $q) (i32.const 3)))
        (i32.store offset=1536 (local.get $q) (i32.add (i32.load offset=1536 (local.get $q)) (i32.const 1)))
        (local.set $p (i32.add (local.get $p) (i32.const 32)))
        (br $next))))

  ;; build.ts's sweepAxis: the cheapest split of one axis's bins (its cost; the last bin of the
  ;; left side in $bSweepSplit, −1 where none leaves items on both sides).
  (func $bSweep (param $axis i32) (param $last i32) (param $n i32) (result f64)
    (local $k i32) (local $q i32) (local $lo v128) (local $hi v128) (local $left i32)
    (local $best f64) (local $cost f64) (local $d v128) (local $dx f64) (local $dy f64) (local $dz f64)
    (local.set $lo (f32x4.splat (f32.const inf)))
    (local.set $hi (f32x4.splat (f32.const -inf)))
    (local.set $k (local.get $last))
    (block $done
      (loop $next
        (br_if $done (i32.le_s (local.get $k) (i32.const 0)))
        (local.set $q (i32.shl (i32.add (i32.shl (local.get $axis) (i32.const 4)) (local.get $k)) (i32.const 5)))
        (local.set $lo (f32x4.pmin (local.get $lo) (v128.load (local.get $q))))
        (local.set $hi (f32x4.pmax (local.get $hi) (v128.load offset=16 (local.get $q))))
        ;; $bHalfArea, inline
        (local.set $d (f64x2.sub (f64x2.promote_low_f32x4 (local.get $hi)) (f64x2.promote_low_f32x4 (local.get $lo))))
        (local.set $dx (f64x2.extract_lane 0 (local.get $d)))
        (local.set $dy (f64x2.extract_lane 1 (local.get $d)))
        (local.set $dz (f64.sub (f64.promote_f32 (f32x4.extract_lane 2 (local.get $hi)))
                                (f64.promote_f32 (f32x4.extract_lane 2 (local.get $lo)))))
        (f64.store offset=1728 (i32.shl (local.get $k) (i32.const 3))
          (f64.add (f64.add (f64.mul (local.get $dx) (local.get $dy)) (f64.mul (local.get $dy) (local.get $dz)))
                   (f64.mul (local.get $dz) (local.get $dx))))
        (local.set $k (i32.sub (local.get $k) (i32.const 1)))
        (br $next)))
    (local.set $lo (f32x4.splat (f32.const inf)))
    (local.set $hi (f32x4.splat (f32.const -inf)))
    (local.set $best (f64.const inf))
    (global.set $bSweepSplit (i32.const -1))
    (local.set $k (i32.const 0))
    (block $done
      (loop $next
        (br_if $done (i32.ge_s (local.get $k) (local.get $last)))
        (local.set $q (i32.add (i32.shl (local.get $axis) (i32.const 4)) (local.get $k)))
        (local.set $lo (f32x4.pmin (local.get $lo) (v128.load (i32.shl (local.get $q) (i32.const 5)))))
        (local.set $hi (f32x4.pmax (local.get $hi) (v128.load offset=16 (i32.shl (local.get $q) (i32.const 5)))))
        (local.set $left (i32.add (local.get $left) (i32.load offset=1536 (i32.shl (local.get $q) (i32.const 2)))))
        (if (i32.and (i32.ne (local.get $left) (i32.const 0)) (i32.ne (local.get $left) (local.get $n)))
          (then
            (local.set $d (f64x2.sub (f64x2.promote_low_f32x4 (local.get $hi)) (f64x2.promote_low_f32x4 (local.get $lo))))
            (local.set $dx (f64x2.extract_lane 0 (local.get $d)))
            (local.set $dy (f64x2.extract_lane 1 (local.get $d)))
            (local.set $dz (f64.sub (f64.promote_f32 (f32x4.extract_lane 2 (local.get $hi)))
                                    (f64.promote_f32 (f32x4.extract_lane 2 (local.get $lo)))))
            (local.set $cost
              (f64.add
                (f64.mul
                  (f64.add (f64.add (f64.mul (local.get $dx) (local.get $dy)) (f64.mul (local.get $dy) (local.get $dz)))
                           (f64.mul (local.get $dz) (local.get $dx)))
                  (f64.convert_i32_s (local.get $left)))
                (f64.mul (f64.load offset=1736 (i32.shl (local.get $k) (i32.const 3)))
                         (f64.convert_i32_s (i32.sub (local.get $n) (local.get $left))))))
            (if (f64.lt (local.get $cost) (local.get $best))
              (then
                (local.set $best (local.get $cost))
                (global.set $bSweepSplit (local.get $k))))))
        (local.set $k (i32.add (local.get $k) (i32.const 1)))
        (br $next)))
    (local.get $best))

  ;; build.ts's binUnion: the union of bins from … to of one axis (in that order) into node `node`.
  (func $bBinUnion (param $axis i32) (param $from i32) (param $to i32) (param $node i32)
    (local $k i32) (local $q i32) (local $lo v128) (local $hi v128)
    (local.set $lo (f32x4.splat (f32.const inf)))
    (local.set $hi (f32x4.splat (f32.const -inf)))
    (local.set $k (local.get $from))
    (block $done
      (loop $next
        (br_if $done (i32.gt_s (local.get $k) (local.get $to)))
        (local.set $q (i32.shl (i32.add (i32.shl (local.get $axis) (i32.const 4)) (local.get $k)) (i32.const 5)))
        (local.set $lo (f32x4.pmin (local.get $lo) (v128.load (local.get $q))))
        (local.set $hi (f32x4.pmax (local.get $hi) (v128.load offset=16 (local.get $q))))
        (local.set $k (i32.add (local.get $k) (i32.const 1)))
        (br $next)))
    (call $bStoreBox (local.get $node) (local.get $lo) (local.get $hi)))

  ;; build.ts's partition: items [s, e) whose bin is ≤ split first; where the rest start. An item's
  ;; bin ($bBinOf of v) is ≤ split exactly where !(v ≥ split + 1), NaN included.
  (func $bPartition (param $s i32) (param $e i32) (param $axis i32) (param $lo2 f64) (param $scale f64)
    (param $split i32) (result i32)
    (local $i i32) (local $j i32) (local $p i32) (local $q i32) (local $t0 v128) (local $t1 v128) (local $bound f64)
    (local.set $bound (f64.convert_i32_s (i32.add (local.get $split) (i32.const 1))))
    (local.set $i (local.get $s))
    (local.set $j (i32.sub (local.get $e) (i32.const 1)))
    (local.set $p (i32.add (global.get $bItems) (i32.add (i32.shl (local.get $i) (i32.const 5)) (i32.shl (local.get $axis) (i32.const 2)))))
    (local.set $q (i32.add (global.get $bItems) (i32.add (i32.shl (local.get $j) (i32.const 5)) (i32.shl (local.get $axis) (i32.const 2)))))
    (block $out
      (loop $again
        (block $done
          (loop $next
            (br_if $done (i32.gt_s (local.get $i) (local.get $j)))
            (br_if $done
              (f64.ge
                (f64.mul
                  (f64.sub
                    (f64.add (f64.promote_f32 (f32.load (local.get $p))) (f64.promote_f32 (f32.load offset=16 (local.get $p))))
                    (local.get $lo2))
                  (local.get $scale))
                (local.get $bound)))
            (local.set $i (i32.add (local.get $i) (i32.const 1)))
            (local.set $p (i32.add (local.get $p) (i32.const 32)))
            (br $next)))
        (block $done
          (loop $next
            (br_if $done (i32.gt_s (local.get $i) (local.get $j)))
            (br_if $done
              (i32.eqz
                (f64.ge
                  (f64.mul
                    (f64.sub
                      (f64.add (f64.promote_f32 (f32.load (local.get $q))) (f64.promote_f32 (f32.load offset=16 (local.get $q))))
                      (local.get $lo2))
                    (local.get $scale))
                  (local.get $bound))))
            (local.set $j (i32.sub (local.get $j) (i32.const 1)))
            (local.set $q (i32.sub (local.get $q) (i32.const 32)))
            (br $next)))
        (br_if $out (i32.ge_s (local.get $i) (local.get $j)))
        ;; swap the two items (p and q point at their axis's word)
        (local.set $p (i32.sub (local.get $p) (i32.shl (local.get $axis) (i32.const 2))))
        (local.set $q (i32.sub (local.get $q) (i32.shl (local.get $axis) (i32.const 2))))
        (local.set $t0 (v128.load (local.get $p)))
        (local.set $t1 (v128.load offset=16 (local.get $p)))
        (v128.store (local.get $p) (v128.load (local.get $q)))
        (v128.store offset=16 (local.get $p) (v128.load offset=16 (local.get $q)))
        (v128.store (local.get $q) (local.get $t0))
        (v128.store offset=16 (local.get $q) (local.get $t1))
        (local.set $p (i32.add (local.get $p) (i32.add (i32.const 32) (i32.shl (local.get $axis) (i32.const 2)))))
        (local.set $q (i32.sub (local.get $q) (i32.sub (i32.const 32) (i32.shl (local.get $axis) (i32.const 2)))))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (local.set $j (i32.sub (local.get $j) (i32.const 1)))
        (br $again)))
    (local.get $i))

  ;; build.ts's splitSAH for the "sah" strategy: the first item of the right child, its children's
  ;; boxes written at nodes $bSize and $bSize + 1.
  (func $bSplit (param $node i32) (param $s i32) (param $e i32) (result i32)
    (local $n i32) (local $bins i32) (local $last i32) (local $lastF f64) (local $o i32)
    (local $lo v128) (local $hi v128)
    (local $lx f64) (local $ly f64) (local $lz f64) (local $sx f64) (local $sy f64) (local $sz f64)
    (local $ex f64) (local $ey f64) (local $ez f64) (local $binsF f64)
    (local $k i32) (local $longest i32) (local $oneAxis i32) (local $a i32) (local $axis i32) (local $split i32)
    (local $best f64) (local $cost f64) (local $i i32) (local $lo2 f64) (local $scale f64)
    (local.set $n (i32.sub (local.get $e) (local.get $s)))
    ;; bins = max(4, min(n, 16))
    (local.set $bins (select (local.get $n) (i32.const 16) (i32.lt_s (local.get $n) (i32.const 16))))
    (local.set $bins (select (i32.const 4) (local.get $bins) (i32.lt_s (local.get $bins) (i32.const 4))))
    (local.set $last (i32.sub (local.get $bins) (i32.const 1)))
    (local.set $lastF (f64.convert_i32_s (local.get $last)))
    (local.set $binsF (f64.convert_i32_s (local.get $bins)))
    (local.set $o (i32.add (global.get $bBounds) (i32.shl (local.get $node) (i32.const 5))))
    (local.set $lo (v128.load (local.get $o)))
    (local.set $hi (v128.load offset=16 (local.get $o)))
    (local.set $lx (f64.promote_f32 (f32x4.extract_lane 0 (local.get $lo))))
    (local.set $ly (f64.promote_f32 (f32x4.extract_lane 1 (local.get $lo))))
    (local.set $lz (f64.promote_f32 (f32x4.extract_lane 2 (local.get $lo))))
    (local.set $ex (f64.sub (f64.promote_f32 (f32x4.extract_lane 0 (local.get $hi))) (local.get $lx)))
    (local.set $ey (f64.sub (f64.promote_f32 (f32x4.extract_lane 1 (local.get $hi))) (local.get $ly)))
    (local.set $ez (f64.sub (f64.promote_f32 (f32x4.extract_lane 2 (local.get $hi))) (local.get $lz)))
    (local.set $sx (f64.div (local.get $binsF) (f64.mul (f64.const 2) (local.get $ex))))
    (local.set $sy (f64.div (local.get $binsF) (f64.mul (f64.const 2) (local.get $ey))))
    (local.set $sz (f64.div (local.get $binsF) (f64.mul (f64.const 2) (local.get $ez))))
    (local.set $lx (f64.mul (f64.const 2) (local.get $lx)))
    (local.set $ly (f64.mul (f64.const 2) (local.get $ly)))
    (local.set $lz (f64.mul (f64.const 2) (local.get $lz)))
    ;; empty bins on all three axes
    (local.set $a (i32.const 0))
    (loop $axes
      (local.set $k (i32.const 0))
      (loop $clear
        (local.set $i (i32.add (i32.shl (local.get $a) (i32.const 4)) (local.get $k)))
        (v128.store (i32.shl (local.get $i) (i32.const 5)) (f32x4.splat (f32.const inf)))
        (v128.store offset=16 (i32.shl (local.get $i) (i32.const 5)) (f32x4.splat (f32.const -inf)))
        (i32.store offset=1536 (i32.shl (local.get $i) (i32.const 2)) (i32.const 0))
        (local.set $k (i32.add (local.get $k) (i32.const 1)))
        (br_if $clear (i32.lt_s (local.get $k) (local.get $bins))))
      (local.set $a (i32.add (local.get $a) (i32.const 1)))
      (br_if $axes (i32.lt_s (local.get $a) (i32.const 3))))
    (local.set $longest
      (select (i32.const 0)
        (select (i32.const 1) (i32.const 2) (f64.ge (local.get $ey) (local.get $ez)))
        (i32.and (f64.ge (local.get $ex) (local.get $ey)) (f64.ge (local.get $ex) (local.get $ez)))))
    (local.set $oneAxis (i32.ge_s (local.get $n) (i32.const 128)))
    (if (local.get $oneAxis)
      (then
        (call $bBin1 (local.get $s) (local.get $e) (local.get $longest)
          (select (local.get $lx) (select (local.get $ly) (local.get $lz) (i32.eq (local.get $longest) (i32.const 1)))
            (i32.eqz (local.get $longest)))
          (select (local.get $sx) (select (local.get $sy) (local.get $sz) (i32.eq (local.get $longest) (i32.const 1)))
            (i32.eqz (local.get $longest)))
          (local.get $lastF)))
      (else
        (call $bBin3 (local.get $s) (local.get $e)
          (local.get $lx) (local.get $ly) (local.get $lz) (local.get $sx) (local.get $sy) (local.get $sz) (local.get $lastF))))
    (local.set $axis (i32.const -1))
    (local.set $split (i32.const -1))
    (local.set $best (f64.const inf))
    (local.set $a (i32.const 0))
    (loop $axes
      (if (i32.or (i32.eqz (local.get $oneAxis)) (i32.eq (local.get $a) (local.get $longest)))
        (then
          (local.set $cost (call $bSweep (local.get $a) (local.get $last) (local.get $n)))
          (if (f64.lt (local.get $cost) (local.get $best))
            (then
              (local.set $best (local.get $cost))
              (local.set $axis (local.get $a))
              (local.set $split (global.get $bSweepSplit))))))
      (local.set $a (i32.add (local.get $a) (i32.const 1)))
      (br_if $axes (i32.lt_s (local.get $a) (i32.const 3))))
    (if (i32.lt_s (local.get $split) (i32.const 0))
      (then (return (call $bMedianSplit (local.get $s) (local.get $e)))))
    (local.set $lo2 (select (local.get $lx) (select (local.get $ly) (local.get $lz) (i32.eq (local.get $axis) (i32.const 1)))
      (i32.eqz (local.get $axis))))
    (local.set $scale (select (local.get $sx) (select (local.get $sy) (local.get $sz) (i32.eq (local.get $axis) (i32.const 1)))
      (i32.eqz (local.get $axis))))
    (local.set $i (call $bPartition (local.get $s) (local.get $e) (local.get $axis) (local.get $lo2) (local.get $scale)
      (local.get $split)))
    (if (i32.or (i32.eq (local.get $i) (local.get $s)) (i32.eq (local.get $i) (local.get $e)))
      (then (return (call $bMedianSplit (local.get $s) (local.get $e)))))
    (call $bBinUnion (local.get $axis) (i32.const 0) (local.get $split) (global.get $bSize))
    (call $bBinUnion (local.get $axis) (i32.add (local.get $split) (i32.const 1)) (local.get $last)
      (i32.add (global.get $bSize) (i32.const 1)))
    (local.get $i))

  ;; build.ts's splitSAH for the "center" strategy: the middle of the longest axis (two bins),
  ;; the children's boxes from their items.
  (func $bSplitCenter (param $node i32) (param $s i32) (param $e i32) (result i32)
    (local $o i32) (local $lo v128) (local $hi v128) (local $ex f64) (local $ey f64) (local $ez f64)
    (local $axis i32) (local $a0 f64) (local $a1 f64) (local $i i32)
    (local.set $o (i32.add (global.get $bBounds) (i32.shl (local.get $node) (i32.const 5))))
    (local.set $lo (v128.load (local.get $o)))
    (local.set $hi (v128.load offset=16 (local.get $o)))
    (local.set $ex (f64.sub (f64.promote_f32 (f32x4.extract_lane 0 (local.get $hi))) (f64.promote_f32 (f32x4.extract_lane 0 (local.get $lo)))))
    (local.set $ey (f64.sub (f64.promote_f32 (f32x4.extract_lane 1 (local.get $hi))) (f64.promote_f32 (f32x4.extract_lane 1 (local.get $lo)))))
    (local.set $ez (f64.sub (f64.promote_f32 (f32x4.extract_lane 2 (local.get $hi))) (f64.promote_f32 (f32x4.extract_lane 2 (local.get $lo)))))
    (local.set $axis
      (select (i32.const 0)
        (select (i32.const 1) (i32.const 2) (f64.ge (local.get $ey) (local.get $ez)))
        (i32.and (f64.ge (local.get $ex) (local.get $ey)) (f64.ge (local.get $ex) (local.get $ez)))))
    (local.set $a0 (f64.promote_f32 (f32.load (i32.add (local.get $o) (i32.shl (local.get $axis) (i32.const 2))))))
    (local.set $a1 (f64.promote_f32 (f32.load offset=16 (i32.add (local.get $o) (i32.shl (local.get $axis) (i32.const 2))))))
    ;; build.ts's 2 · minimum and scale for two bins; split after bin 0
    (local.set $i (call $bPartition (local.get $s) (local.get $e) (local.get $axis)
      (f64.mul (f64.const 2) (local.get $a0))
      (f64.div (f64.const 2) (f64.mul (f64.const 2) (f64.sub (local.get $a1) (local.get $a0))))
      (i32.const 0)))
    (if (i32.or (i32.eq (local.get $i) (local.get $s)) (i32.eq (local.get $i) (local.get $e)))
      (then (return (call $bMedianSplit (local.get $s) (local.get $e)))))
    (call $bRangeBounds (local.get $s) (local.get $i) (global.get $bSize))
    (call $bRangeBounds (local.get $i) (local.get $e) (i32.add (global.get $bSize) (i32.const 1)))
    (local.get $i))

  ;; build.ts's buildBinary (center ≠ 0: the "center" strategy, else "sah") over n items at `items` (byte addresses of the
  ;; arrays in the module comment's order); returns the binary tree's node count.
  (func (export "buildBinary") (param $n i32) (param $leafSize i32) (param $items i32) (param $bounds i32)
    (param $left i32) (param $right i32) (param $start i32) (param $count i32) (param $center i32) (result i32)
    (local $sp i32) (local $node i32) (local $s i32) (local $e i32) (local $depth i32) (local $m i32) (local $l i32)
    (global.set $bItems (local.get $items))
    (global.set $bBounds (local.get $bounds))
    (global.set $bLeft (local.get $left))
    (global.set $bRight (local.get $right))
    (global.set $bStart (local.get $start))
    (global.set $bCount (local.get $count))
    (call $bRangeBounds (i32.const 0) (local.get $n) (i32.const 0))
    (global.set $bSize (i32.const 1))
    (local.set $sp (i32.const 2048))
    (i32.store (local.get $sp) (i32.const 0))
    (i32.store offset=4 (local.get $sp) (i32.const 0))
    (i32.store offset=8 (local.get $sp) (local.get $n))
    (i32.store offset=12 (local.get $sp) (i32.const 0))
    (local.set $sp (i32.add (local.get $sp) (i32.const 16)))
    (block $done
      (loop $next
        (br_if $done (i32.le_u (local.get $sp) (i32.const 2048)))
        (local.set $sp (i32.sub (local.get $sp) (i32.const 16)))
        (local.set $node (i32.load (local.get $sp)))
        (local.set $s (i32.load offset=4 (local.get $sp)))
        (local.set $e (i32.load offset=8 (local.get $sp)))
        (local.set $depth (i32.load offset=12 (local.get $sp)))
        (local.set $m
          (if (result i32) (i32.le_s (i32.sub (local.get $e) (local.get $s)) (local.get $leafSize))
            (then (i32.const -1))
            (else
              (if (result i32) (i32.ge_s (local.get $depth) (i32.const 48))
                (then (call $bMedianSplit (local.get $s) (local.get $e)))
                (else
                  (if (result i32) (local.get $center)
                    (then (call $bSplitCenter (local.get $node) (local.get $s) (local.get $e)))
                    (else (call $bSplit (local.get $node) (local.get $s) (local.get $e)))))))))
        (if (i32.lt_s (local.get $m) (i32.const 0))
          (then
            (i32.store (i32.add (global.get $bLeft) (i32.shl (local.get $node) (i32.const 2))) (i32.const -1))
            (i32.store (i32.add (global.get $bStart) (i32.shl (local.get $node) (i32.const 2))) (local.get $s))
            (i32.store (i32.add (global.get $bCount) (i32.shl (local.get $node) (i32.const 2)))
              (i32.sub (local.get $e) (local.get $s)))
            (br $next)))
        (local.set $l (global.get $bSize))
        (global.set $bSize (i32.add (local.get $l) (i32.const 2)))
        (i32.store (i32.add (global.get $bLeft) (i32.shl (local.get $node) (i32.const 2))) (local.get $l))
        (i32.store (i32.add (global.get $bRight) (i32.shl (local.get $node) (i32.const 2)))
          (i32.add (local.get $l) (i32.const 1)))
        ;; the right child below the left on the stack: the left subtree is built first
        (i32.store (local.get $sp) (i32.add (local.get $l) (i32.const 1)))
        (i32.store offset=4 (local.get $sp) (local.get $m))
        (i32.store offset=8 (local.get $sp) (local.get $e))
        (i32.store offset=12 (local.get $sp) (i32.add (local.get $depth) (i32.const 1)))
        (i32.store offset=16 (local.get $sp) (local.get $l))
        (i32.store offset=20 (local.get $sp) (local.get $s))
        (i32.store offset=24 (local.get $sp) (local.get $m))
        (i32.store offset=28 (local.get $sp) (i32.add (local.get $depth) (i32.const 1)))
        (local.set $sp (i32.add (local.get $sp) (i32.const 32)))
        (br $next)))
    (global.get $bSize))

  ;; src/bvh/mesh.ts's triangleBounds: n triangles' item bounds at `items`, from `positions` (nv
  ;; vertices, 16 bytes readable past the last) and `indices` (indexBytes 2 or 4; 0: none). Each
  ;; box is the f32x4.min / max of its three vertices, as Math.min / max; a triangle with an index
  ;; past nv or a NaN coordinate gets the empty box.
  (func (export "triangleBounds") (param $n i32) (param $nv i32) (param $positions i32) (param $indices i32)
    (param $indexBytes i32) (param $items i32)
    (local $t i32) (local $ia i32) (local $ib i32) (local $ic i32) (local $p i32) (local $q i32)
    (local $a v128) (local $b v128) (local $c v128) (local $mn v128) (local $lo v128) (local $hi v128)
    (local.set $q (local.get $items))
    (block $done
      (loop $next
        (br_if $done (i32.ge_u (local.get $t) (local.get $n)))
        (local.set $p (i32.add (local.get $indices) (i32.mul (local.get $t) (i32.mul (local.get $indexBytes) (i32.const 3)))))
        (if (i32.eq (local.get $indexBytes) (i32.const 4))
          (then
            (local.set $ia (i32.load (local.get $p)))
            (local.set $ib (i32.load offset=4 (local.get $p)))
            (local.set $ic (i32.load offset=8 (local.get $p))))
          (else
            (if (i32.eq (local.get $indexBytes) (i32.const 2))
              (then
                (local.set $ia (i32.load16_u (local.get $p)))
                (local.set $ib (i32.load16_u offset=2 (local.get $p)))
                (local.set $ic (i32.load16_u offset=4 (local.get $p))))
              (else
                (local.set $ia (i32.mul (local.get $t) (i32.const 3)))
                (local.set $ib (i32.add (local.get $ia) (i32.const 1)))
                (local.set $ic (i32.add (local.get $ia) (i32.const 2)))))))
        (local.set $lo (f32x4.splat (f32.const inf)))
        (local.set $hi (f32x4.splat (f32.const -inf)))
        (if (i32.and (i32.lt_u (local.get $ia) (local.get $nv))
              (i32.and (i32.lt_u (local.get $ib) (local.get $nv)) (i32.lt_u (local.get $ic) (local.get $nv))))
          (then
            (local.set $a (v128.load (i32.add (local.get $positions) (i32.mul (local.get $ia) (i32.const 12)))))
            (local.set $b (v128.load (i32.add (local.get $positions) (i32.mul (local.get $ib) (i32.const 12)))))
            (local.set $c (v128.load (i32.add (local.get $positions) (i32.mul (local.get $ic) (i32.const 12)))))
            (local.set $mn (f32x4.min (f32x4.min (local.get $a) (local.get $b)) (local.get $c)))
            (local.set $b (f32x4.max (f32x4.max (local.get $a) (local.get $b)) (local.get $c)))
            (local.set $a (local.get $mn))
            ;; lanes 0-2 (lane 3 is the next vertex's): none NaN
            (if (i32.eqz (i32.and (i32.const 7)
                  (i32x4.bitmask (v128.or (f32x4.ne (local.get $a) (local.get $a)) (f32x4.ne (local.get $b) (local.get $b))))))
              (then
                (local.set $lo (local.get $a))
                (local.set $hi (local.get $b))))))
        (v128.store (local.get $q) (i32x4.replace_lane 3 (local.get $lo) (local.get $t)))
        (v128.store offset=16 (local.get $q) (f32x4.replace_lane 3 (local.get $hi) (f32.const 0)))
        (local.set $q (i32.add (local.get $q) (i32.const 32)))
        (local.set $t (i32.add (local.get $t) (i32.const 1)))
        (br $next))))
