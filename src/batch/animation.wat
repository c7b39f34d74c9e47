;; glmx batch kernels: keyframe clip sampling (glTF 2.0 STEP / LINEAR / CUBICSPLINE) and pose
;; blending, WebAssembly SIMD in float64 (f64x2) so that every formula is the js backend's
;; (src/animation/keyframes.ts, src/batch/animation.ts), operation for operation: translations,
;; scales, STEP and CUBICSPLINE rotations and blends come out bit for bit as the js backend;
;; LINEAR rotations differ only in the sine (a polynomial here, Math.sin there).
;;
;; Module fields only: scripts/build-wasm.mjs joins the .wat files of src/batch/ into one
;; module (see vectors.wat). Byte addresses. A packed clip (src/batch/animation.ts) as copied
;; into memory: $hdr 7 i32 per channel (target, path 0/1/2 = T/R/S, mode 0/1/2 =
;; STEP/LINEAR/CUBICSPLINE, first time, keyframe count, first value, and 1 where its times are
;; the previous channel's and strictly increase: its interval and u are then that channel's),
;; $times (f32), $values (f32), and $arcs: 2 f64 per keyframe time, for LINEAR rotations the
;; slerp's angle θ of the interval starting there (0 ≤ θ ≤ π/2: the shorter arc) and ±1/sin θ
;; (negative when the end keyframe is negated to take the shorter arc; ±1 below θ = 1e-8), from
;; the js slerp's own code in packClip.

  ;; keyframes.ts's findInterval after its hint failed: binary search for times[lo] ≤ t < times[lo + 1].
  (func $search (param $tb i32) (param $n i32) (param $t f64) (result i32)
    (local $lo i32) (local $hi i32) (local $mid i32)
    (local.set $hi (i32.sub (local.get $n) (i32.const 1)))
    (block $found
      (loop $halve
        (br_if $found (i32.le_s (i32.sub (local.get $hi) (local.get $lo)) (i32.const 1)))
        (local.set $mid (i32.shr_u (i32.add (local.get $lo) (local.get $hi)) (i32.const 1)))
        (if (f64.le (f64.promote_f32 (f32.load (i32.add (local.get $tb) (i32.shl (local.get $mid) (i32.const 2))))) (local.get $t))
          (then (local.set $lo (local.get $mid)))
          (else (local.set $hi (local.get $mid))))
        (br $halve)))
    (local.get $lo))

  ;; One Hermite component: h00·v_a + h10·out_a + h01·v_b + h11·in_b ($wb: bytes per value).
  (func $hermite1 (param $a i32) (param $b i32) (param $wb i32)
    (param $h00 f64) (param $h10 f64) (param $h01 f64) (param $h11 f64) (result f64)
    (f64.add
      (f64.add
        (f64.add
          (f64.mul (local.get $h00) (f64.promote_f32 (f32.load (local.get $a))))
          (f64.mul (local.get $h10) (f64.promote_f32 (f32.load (i32.add (local.get $a) (local.get $wb))))))
        (f64.mul (local.get $h01) (f64.promote_f32 (f32.load (local.get $b)))))
      (f64.mul (local.get $h11) (f64.promote_f32 (f32.load (i32.sub (local.get $b) (local.get $wb)))))))

  ;; CUBICSPLINE: keyframes.ts's hermite (factored basis; a rotation normalized, zero stays zero).
  (func $hermite (param $out i32) (param $a i32) (param $b i32) (param $width i32) (param $s f64) (param $td f64)
    (param $rotation i32)
    (local $r f64) (local $ss f64) (local $h00 f64) (local $h10 f64) (local $h01 f64) (local $h11 f64)
    (local $wb i32) (local $x f64) (local $y f64) (local $z f64) (local $w f64) (local $len f64) (local $inv f64)
    (local.set $r (f64.sub (f64.const 1) (local.get $s)))
    (local.set $ss (f64.mul (local.get $s) (local.get $s)))
    (local.set $h00 (f64.mul (f64.mul (local.get $r) (local.get $r)) (f64.add (f64.const 1) (f64.mul (f64.const 2) (local.get $s)))))
    (local.set $h10 (f64.mul (f64.mul (f64.mul (local.get $s) (local.get $r)) (local.get $r)) (local.get $td)))
    (local.set $h01 (f64.mul (local.get $ss) (f64.sub (f64.const 3) (f64.mul (f64.const 2) (local.get $s)))))
    (local.set $h11 (f64.mul (f64.mul (f64.neg (local.get $ss)) (local.get $r)) (local.get $td)))
    (local.set $wb (i32.shl (local.get $width) (i32.const 2)))
    (local.set $x (call $hermite1 (local.get $a) (local.get $b) (local.get $wb)
      (local.get $h00) (local.get $h10) (local.get $h01) (local.get $h11)))
    (local.set $y (call $hermite1 (i32.add (local.get $a) (i32.const 4)) (i32.add (local.get $b) (i32.const 4)) (local.get $wb)
      (local.get $h00) (local.get $h10) (local.get $h01) (local.get $h11)))
    (local.set $z (call $hermite1 (i32.add (local.get $a) (i32.const 8)) (i32.add (local.get $b) (i32.const 8)) (local.get $wb)
      (local.get $h00) (local.get $h10) (local.get $h01) (local.get $h11)))
    (if (i32.eqz (local.get $rotation))
      (then
        (f32.store (local.get $out) (f32.demote_f64 (local.get $x)))
        (f32.store offset=4 (local.get $out) (f32.demote_f64 (local.get $y)))
        (f32.store offset=8 (local.get $out) (f32.demote_f64 (local.get $z)))
        (return)))
    (local.set $w (call $hermite1 (i32.add (local.get $a) (i32.const 12)) (i32.add (local.get $b) (i32.const 12)) (local.get $wb)
      (local.get $h00) (local.get $h10) (local.get $h01) (local.get $h11)))
    (local.set $len
      (f64.sqrt
        (f64.add
          (f64.add
            (f64.add (f64.mul (local.get $x) (local.get $x)) (f64.mul (local.get $y) (local.get $y)))
            (f64.mul (local.get $z) (local.get $z)))
          (f64.mul (local.get $w) (local.get $w)))))
    (local.set $inv (select (f64.div (f64.const 1) (local.get $len)) (f64.const 1) (f64.gt (local.get $len) (f64.const 0))))
    (f32.store (local.get $out) (f32.demote_f64 (f64.mul (local.get $x) (local.get $inv))))
    (f32.store offset=4 (local.get $out) (f32.demote_f64 (f64.mul (local.get $y) (local.get $inv))))
    (f32.store offset=8 (local.get $out) (f32.demote_f64 (f64.mul (local.get $z) (local.get $inv))))
    (f32.store offset=12 (local.get $out) (f32.demote_f64 (f64.mul (local.get $w) (local.get $inv)))))

  ;; $m instances of a clip of $channels channels: instance i at time f64 $inst[i], into nodes
  ;; i·$per + target of $R (4 floats per node, $rLen floats), $T and $S (3, $tLen, $sLen); a
  ;; channel whose node does not fit is skipped. Instances below $hinted read and update their
  ;; cursors at $cur + 4 (i·$channels + c); the others start from hint 0. Per channel,
  ;; keyframes.ts's sampleChannel, inline (calls are not inlined by every engine): t clamped,
  ;; the interval from the hint, the one after it or binary search; STEP and keyframe times copy
  ;; the keyframe's bits; LINEAR vec3 a·(1 − u) + b·u; LINEAR rotation s0·a + s1·b, s0 =
  ;; sin((1 − u)θ)/sin θ, s1 = ±sin(uθ)/sin θ with θ and ±1/sin θ from the arcs (the sign takes
  ;; b to the shorter arc, exactly as negating b), the two sines at once in f64x2 by the Taylor
  ;; series to x^21 (x ≤ π/2: truncation below 2^-59 relative) in Estrin's scheme (a short
  ;; dependency chain); weights 1 − u and u below θ = 1e-8; CUBICSPLINE by $hermite.
  (func (export "sampleClip") (param $hdr i32) (param $channels i32) (param $times i32) (param $values i32) (param $arcs i32)
    (param $inst i32) (param $m i32) (param $per i32) (param $cur i32) (param $hinted i32)
    (param $R i32) (param $rLen i32) (param $T i32) (param $tLen i32) (param $S i32) (param $sLen i32)
    (local $i i32) (local $c i32) (local $h i32) (local $cp i32) (local $t f64) (local $node i32) (local $path i32)
    (local $width i32) (local $out i32) (local $len i32) (local $ts i32) (local $k i32) (local $hint i32)
    (local $tb i32) (local $n i32) (local $vb i32) (local $mode i32) (local $rotation i32)
    (local $stride i32) (local $at i32) (local $t0 f64) (local $td f64) (local $u f64) (local $u0 f64) (local $a i32) (local $b i32)
    (local $arc i32) (local $theta f64) (local $sin f64) (local $w v128) (local $x v128) (local $x2 v128) (local $p v128)
    (local $s0 v128) (local $s1 v128) (local $x4 v128) (local $x8 v128) (local $cached i32) (local $ck i32) (local $interp i32)
    (block $instances
      (loop $instance
        (br_if $instances (i32.ge_s (local.get $i) (local.get $m)))
        (local.set $t (f64.load (i32.add (local.get $inst) (i32.shl (local.get $i) (i32.const 3)))))
        (local.set $h (local.get $hdr))
        (local.set $cp (i32.add (local.get $cur) (i32.shl (i32.mul (local.get $i) (local.get $channels)) (i32.const 2))))
        (local.set $c (i32.const 0))
        (local.set $cached (i32.const -2))
        (block $channels
          (loop $channel
            (br_if $channels (i32.ge_s (local.get $c) (local.get $channels)))
            (local.set $node (i32.add (i32.mul (local.get $i) (local.get $per)) (i32.load (local.get $h))))
            (local.set $path (i32.load offset=4 (local.get $h)))
            (local.set $rotation (i32.eq (local.get $path) (i32.const 1)))
            (if (local.get $rotation)
              (then (local.set $width (i32.const 4)) (local.set $out (local.get $R)) (local.set $len (local.get $rLen)))
              (else
                (local.set $width (i32.const 3))
                (if (i32.eqz (local.get $path))
                  (then (local.set $out (local.get $T)) (local.set $len (local.get $tLen)))
                  (else (local.set $out (local.get $S)) (local.set $len (local.get $sLen))))))
            (block $skip
              (br_if $skip (i32.lt_s (local.get $node) (i32.const 0)))
              (br_if $skip (i32.gt_s (i32.mul (i32.add (local.get $node) (i32.const 1)) (local.get $width)) (local.get $len)))
              (local.set $out (i32.add (local.get $out) (i32.shl (i32.mul (local.get $node) (local.get $width)) (i32.const 2))))
              (local.set $hint (select (i32.load (local.get $cp)) (i32.const 0) (i32.lt_s (local.get $i) (local.get $hinted))))
              (local.set $ts (i32.load offset=12 (local.get $h)))
              (local.set $tb (i32.add (local.get $times) (i32.shl (local.get $ts) (i32.const 2))))
              (local.set $n (i32.load offset=16 (local.get $h)))
              (local.set $vb (i32.add (local.get $values) (i32.shl (i32.load offset=20 (local.get $h)) (i32.const 2))))
              (local.set $mode (i32.load offset=8 (local.get $h)))
              (local.set $stride (select (i32.mul (local.get $width) (i32.const 3)) (local.get $width) (i32.eq (local.get $mode) (i32.const 2))))
              (local.set $at (select (local.get $width) (i32.const 0) (i32.eq (local.get $mode) (i32.const 2))))
              ;; the interval and u, or those of the channel before when its times are the same
              (if (i32.and (i32.load offset=24 (local.get $h)) (i32.eq (local.get $cached) (i32.sub (local.get $c) (i32.const 1))))
                (then (local.set $k (local.get $ck)))
                (else
                  (local.set $k (i32.const 0))
                  (local.set $interp (i32.const 0))
                  (block $decided
                    (br_if $decided (i32.eq (local.get $n) (i32.const 1)))
                    (br_if $decided (i32.eqz (f64.gt (local.get $t) (f64.promote_f32 (f32.load (local.get $tb))))))
                    (if (f64.ge (local.get $t) (f64.promote_f32 (f32.load (i32.add (local.get $tb) (i32.shl (i32.sub (local.get $n) (i32.const 1)) (i32.const 2))))))
                      (then (local.set $k (i32.sub (local.get $n) (i32.const 1))) (br $decided)))
                    ;; the hint, the one after it, else binary search
                    (block $found
                      (if (i32.and (i32.ge_s (local.get $hint) (i32.const 0)) (i32.lt_s (local.get $hint) (i32.sub (local.get $n) (i32.const 1))))
                        (then
                          (if (f64.le (f64.promote_f32 (f32.load (i32.add (local.get $tb) (i32.shl (local.get $hint) (i32.const 2))))) (local.get $t))
                            (then
                              (local.set $k (local.get $hint))
                              (br_if $found (f64.lt (local.get $t) (f64.promote_f32 (f32.load (i32.add (local.get $tb) (i32.shl (i32.add (local.get $hint) (i32.const 1)) (i32.const 2)))))))
                              (local.set $k (i32.add (local.get $hint) (i32.const 1)))
                              (if (i32.lt_s (local.get $hint) (i32.sub (local.get $n) (i32.const 2)))
                                (then (br_if $found (f64.lt (local.get $t) (f64.promote_f32 (f32.load (i32.add (local.get $tb) (i32.shl (i32.add (local.get $hint) (i32.const 2)) (i32.const 2)))))))))))))
                      (local.set $k (call $search (local.get $tb) (local.get $n) (local.get $t))))
                    (local.set $t0 (f64.promote_f32 (f32.load (i32.add (local.get $tb) (i32.shl (local.get $k) (i32.const 2))))))
                    (br_if $decided (f64.eq (local.get $t) (local.get $t0)))
                    (local.set $td (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $tb) (i32.shl (i32.add (local.get $k) (i32.const 1)) (i32.const 2))))) (local.get $t0)))
                    (local.set $u (f64.div (f64.sub (local.get $t) (local.get $t0)) (local.get $td)))
                    (local.set $interp (i32.const 1)))
                  (local.set $ck (local.get $k))))
              (local.set $cached (local.get $c))
              (block $sampled
                (block $copy
                  (br_if $copy (i32.eqz (local.get $interp)))
                  (br_if $copy (i32.eqz (local.get $mode)))
                  (local.set $a
                    (i32.add (local.get $vb)
                      (i32.shl (i32.add (local.get $at) (i32.mul (local.get $k) (local.get $stride))) (i32.const 2))))
                  (local.set $b (i32.add (local.get $a) (i32.shl (local.get $stride) (i32.const 2))))
                  (if (i32.eq (local.get $mode) (i32.const 2))
                    (then
                      (call $hermite (local.get $out) (local.get $a) (local.get $b) (local.get $width) (local.get $u) (local.get $td)
                        (local.get $rotation))
                      (br $sampled)))
                  (local.set $u0 (f64.sub (f64.const 1) (local.get $u)))
                  (if (i32.eqz (local.get $rotation))
                    (then
                      (v128.store64_lane 0 (local.get $out)
                        (f32x4.demote_f64x2_zero
                          (f64x2.add
                            (f64x2.mul (f64x2.promote_low_f32x4 (v128.load64_zero (local.get $a))) (f64x2.splat (local.get $u0)))
                            (f64x2.mul (f64x2.promote_low_f32x4 (v128.load64_zero (local.get $b))) (f64x2.splat (local.get $u))))))
                      (f32.store offset=8 (local.get $out)
                        (f32.demote_f64
                          (f64.add
                            (f64.mul (f64.promote_f32 (f32.load offset=8 (local.get $a))) (local.get $u0))
                            (f64.mul (f64.promote_f32 (f32.load offset=8 (local.get $b))) (local.get $u)))))
                      (br $sampled)))
                  (local.set $arc (i32.add (local.get $arcs) (i32.shl (i32.add (local.get $ts) (local.get $k)) (i32.const 4))))
                  (local.set $theta (f64.load (local.get $arc)))
                  (local.set $sin (f64.load offset=8 (local.get $arc)))
                  (local.set $w (f64x2.replace_lane 1 (f64x2.splat (local.get $u0)) (local.get $u)))
                  (if (i32.eqz (f64.lt (local.get $theta) (f64.const 1e-8)))
                    (then
                    (local.set $x (f64x2.mul (local.get $w) (f64x2.splat (local.get $theta))))
                    (local.set $x2 (f64x2.mul (local.get $x) (local.get $x)))
                    (local.set $x4 (f64x2.mul (local.get $x2) (local.get $x2)))
                    (local.set $x8 (f64x2.mul (local.get $x4) (local.get $x4)))
                    ;; Estrin: (c0 + c1 y) + y²(c2 + c3 y) + y⁴((c4 + c5 y) + y²(c6 + c7 y)) + y⁸(c8 + c9 y), y = x²
                    (local.set $p
                      (f64x2.add
                        (f64x2.add
                          (f64x2.add (f64x2.add (f64x2.splat (f64.const -1.6666666666666666e-1)) (f64x2.mul (f64x2.splat (f64.const 8.3333333333333332e-3)) (local.get $x2)))
                            (f64x2.mul (local.get $x4) (f64x2.add (f64x2.splat (f64.const -1.9841269841269841e-4)) (f64x2.mul (f64x2.splat (f64.const 2.7557319223985893e-6)) (local.get $x2)))))
                          (f64x2.mul (local.get $x8)
                            (f64x2.add (f64x2.add (f64x2.splat (f64.const -2.5052108385441720e-8)) (f64x2.mul (f64x2.splat (f64.const 1.6059043836821613e-10)) (local.get $x2)))
                              (f64x2.mul (local.get $x4) (f64x2.add (f64x2.splat (f64.const -7.6471637318198164e-13)) (f64x2.mul (f64x2.splat (f64.const 2.8114572543455206e-15)) (local.get $x2)))))))
                        (f64x2.mul (f64x2.mul (local.get $x8) (local.get $x8)) (f64x2.add (f64x2.splat (f64.const -8.2206352466243295e-18)) (f64x2.mul (f64x2.splat (f64.const 1.9572941063391263e-20)) (local.get $x2))))))
                    (local.set $w (f64x2.add (local.get $x) (f64x2.mul (f64x2.mul (local.get $x) (local.get $x2)) (local.get $p))))))
                  (local.set $w
                    (f64x2.mul (local.get $w) (f64x2.replace_lane 1 (f64x2.splat (f64.abs (local.get $sin))) (local.get $sin))))
                  (local.set $s0 (f64x2.splat (f64x2.extract_lane 0 (local.get $w))))
                  (local.set $s1 (f64x2.splat (f64x2.extract_lane 1 (local.get $w))))
                  (v128.store (local.get $out)
                    (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
                      (f32x4.demote_f64x2_zero
                        (f64x2.add
                          (f64x2.mul (local.get $s0) (f64x2.promote_low_f32x4 (v128.load64_zero (local.get $a))))
                          (f64x2.mul (local.get $s1) (f64x2.promote_low_f32x4 (v128.load64_zero (local.get $b))))))
                      (f32x4.demote_f64x2_zero
                        (f64x2.add
                          (f64x2.mul (local.get $s0) (f64x2.promote_low_f32x4 (v128.load64_zero offset=8 (local.get $a))))
                          (f64x2.mul (local.get $s1) (f64x2.promote_low_f32x4 (v128.load64_zero offset=8 (local.get $b))))))))
                  (br $sampled))
                ;; the keyframe's value, bit for bit; the hint stays in the last interval
                (local.set $a
                  (i32.add (local.get $vb)
                    (i32.shl (i32.add (local.get $at) (i32.mul (local.get $k) (local.get $stride))) (i32.const 2))))
                (i64.store (local.get $out) (i64.load (local.get $a)))
                (i32.store offset=8 (local.get $out) (i32.load offset=8 (local.get $a)))
                (if (local.get $rotation)
                  (then (i32.store offset=12 (local.get $out) (i32.load offset=12 (local.get $a)))))
                (if (i32.eq (local.get $k) (i32.sub (local.get $n) (i32.const 1)))
                  (then (local.set $k (i32.sub (local.get $k) (i32.const 1))))))
              (if (i32.lt_s (local.get $i) (local.get $hinted))
                (then (i32.store (local.get $cp) (local.get $k)))))
            (local.set $h (i32.add (local.get $h) (i32.const 28)))
            (local.set $cp (i32.add (local.get $cp) (i32.const 4)))
            (local.set $c (i32.add (local.get $c) (i32.const 1)))
            (br $channel)))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br $instance))))

  ;; blendPoses (animation.ts), the same float64 operations in the same order: $n nodes of $K
  ;; poses (pose k's node i at index k·$n + i of $q (4 floats), $t and $s (3 floats)), f64
  ;; weights $w (already 1 for pose 0 and 0 for the others where the weights sum to 0 or
  ;; less), $norm the translations' and scales' factor (1 / Σ w, or 1). Per node: each
  ;; quaternion's weight negated where its dot product with pose 0's is negative, the weighted
  ;; sums, the quaternion divided by its length (pose 0's where that is 0).
  (func (export "blendPoses") (param $q i32) (param $t i32) (param $s i32) (param $w i32) (param $K i32) (param $n i32)
    (param $norm f64) (param $outQ i32) (param $outT i32) (param $outS i32)
    (local $i i32) (local $k i32) (local $a0 v128) (local $a1 v128) (local $q0 v128) (local $q1 v128)
    (local $x0 v128) (local $x1 v128) (local $t0 v128) (local $s0 v128) (local $tz f64) (local $sz f64)
    (local $p0 v128) (local $p1 v128) (local $wk f64) (local $sw f64) (local $len f64) (local $qa i32) (local $va i32)
    (block $done
      (loop $node
        (br_if $done (i32.ge_s (local.get $i) (local.get $n)))
        (local.set $qa (i32.add (local.get $q) (i32.shl (local.get $i) (i32.const 4))))
        (local.set $a0 (f64x2.promote_low_f32x4 (v128.load64_zero (local.get $qa))))
        (local.set $a1 (f64x2.promote_low_f32x4 (v128.load64_zero offset=8 (local.get $qa))))
        (local.set $x0 (f64x2.splat (f64.const 0)))
        (local.set $x1 (f64x2.splat (f64.const 0)))
        (local.set $t0 (f64x2.splat (f64.const 0)))
        (local.set $s0 (f64x2.splat (f64.const 0)))
        (local.set $tz (f64.const 0))
        (local.set $sz (f64.const 0))
        (local.set $k (i32.const 0))
        (block $poses
          (loop $pose
            (br_if $poses (i32.ge_s (local.get $k) (local.get $K)))
            (local.set $wk (f64.load (i32.add (local.get $w) (i32.shl (local.get $k) (i32.const 3)))))
            (local.set $qa
              (i32.add (local.get $q)
                (i32.shl (i32.add (i32.mul (local.get $k) (local.get $n)) (local.get $i)) (i32.const 4))))
            (local.set $q0 (f64x2.promote_low_f32x4 (v128.load64_zero (local.get $qa))))
            (local.set $q1 (f64x2.promote_low_f32x4 (v128.load64_zero offset=8 (local.get $qa))))
            (local.set $p0 (f64x2.mul (local.get $a0) (local.get $q0)))
            (local.set $p1 (f64x2.mul (local.get $a1) (local.get $q1)))
            (local.set $sw
              (select (f64.neg (local.get $wk)) (local.get $wk)
                (f64.lt
                  (f64.add
                    (f64.add
                      (f64.add (f64x2.extract_lane 0 (local.get $p0)) (f64x2.extract_lane 1 (local.get $p0)))
                      (f64x2.extract_lane 0 (local.get $p1)))
                    (f64x2.extract_lane 1 (local.get $p1)))
                  (f64.const 0))))
            (local.set $x0 (f64x2.add (local.get $x0) (f64x2.mul (f64x2.splat (local.get $sw)) (local.get $q0))))
            (local.set $x1 (f64x2.add (local.get $x1) (f64x2.mul (f64x2.splat (local.get $sw)) (local.get $q1))))
            (local.set $va (i32.mul (i32.add (i32.mul (local.get $k) (local.get $n)) (local.get $i)) (i32.const 12)))
            (local.set $t0
              (f64x2.add (local.get $t0)
                (f64x2.mul (f64x2.splat (local.get $wk))
                  (f64x2.promote_low_f32x4 (v128.load64_zero (i32.add (local.get $t) (local.get $va)))))))
            (local.set $tz
              (f64.add (local.get $tz)
                (f64.mul (local.get $wk) (f64.promote_f32 (f32.load offset=8 (i32.add (local.get $t) (local.get $va)))))))
            (local.set $s0
              (f64x2.add (local.get $s0)
                (f64x2.mul (f64x2.splat (local.get $wk))
                  (f64x2.promote_low_f32x4 (v128.load64_zero (i32.add (local.get $s) (local.get $va)))))))
            (local.set $sz
              (f64.add (local.get $sz)
                (f64.mul (local.get $wk) (f64.promote_f32 (f32.load offset=8 (i32.add (local.get $s) (local.get $va)))))))
            (local.set $k (i32.add (local.get $k) (i32.const 1)))
            (br $pose)))
        (local.set $p0 (f64x2.mul (local.get $x0) (local.get $x0)))
        (local.set $p1 (f64x2.mul (local.get $x1) (local.get $x1)))
        (local.set $len
          (f64.sqrt
            (f64.add
              (f64.add
                (f64.add (f64x2.extract_lane 0 (local.get $p0)) (f64x2.extract_lane 1 (local.get $p0)))
                (f64x2.extract_lane 0 (local.get $p1)))
              (f64x2.extract_lane 1 (local.get $p1)))))
        (local.set $qa (i32.add (local.get $outQ) (i32.shl (local.get $i) (i32.const 4))))
        (if (f64.gt (local.get $len) (f64.const 0))
          (then
            (v128.store (local.get $qa)
              (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23
                (f32x4.demote_f64x2_zero (f64x2.div (local.get $x0) (f64x2.splat (local.get $len))))
                (f32x4.demote_f64x2_zero (f64x2.div (local.get $x1) (f64x2.splat (local.get $len)))))))
          (else
            (v128.store (local.get $qa) (v128.load (i32.add (local.get $q) (i32.shl (local.get $i) (i32.const 4)))))))
        (local.set $va (i32.mul (local.get $i) (i32.const 12)))
        (v128.store64_lane 0 (i32.add (local.get $outT) (local.get $va))
          (f32x4.demote_f64x2_zero (f64x2.mul (local.get $t0) (f64x2.splat (local.get $norm)))))
        (f32.store offset=8 (i32.add (local.get $outT) (local.get $va)) (f32.demote_f64 (f64.mul (local.get $tz) (local.get $norm))))
        (v128.store64_lane 0 (i32.add (local.get $outS) (local.get $va))
          (f32x4.demote_f64x2_zero (f64x2.mul (local.get $s0) (f64x2.splat (local.get $norm)))))
        (f32.store offset=8 (i32.add (local.get $outS) (local.get $va)) (f32.demote_f64 (f64.mul (local.get $sz) (local.get $norm))))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br $node))))
