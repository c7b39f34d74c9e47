;; glmx batch kernels: mat4s by the thousand (compose from TRS, multiply, scene-graph
;; world matrices), WebAssembly SIMD (f32x4).
;;
;; Module fields only: scripts/build-wasm.mjs joins the .wat files of src/batch/ into
;; one module (see vectors.wat). Byte addresses; a mat4 is 64 bytes, column-major, one
;; column per f32x4; quaternions 16 bytes, vec3s 12 bytes, packed.
;;
;; Every result is gl-matrix's expression evaluated in float32, rounded after each
;; operation in gl-matrix's order (gl-matrix evaluates in float64 and rounds once on
;; store); src/batch/matrices.ts states the resulting bound.

  ;; out[i] = a[i] · b[i], as mat4.multiply: column j of out is
  ;; ((a.c0 * b[j][0] + a.c1 * b[j][1]) + a.c2 * b[j][2]) + a.c3 * b[j][3].
  ;; $as or $bs = 0 reuses one matrix for every i. a[i] is read whole first and column j
  ;; of b[i] before column j of out is written, so out may be a or b (same addresses).
  (func $multiply (export "multiply") (param $a i32) (param $as i32) (param $b i32) (param $bs i32) (param $out i32) (param $n i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $c3 v128)
    (if (i32.le_s (local.get $n) (i32.const 0)) (then (return)))
    (loop $next
      (local.set $c0 (v128.load offset=0 (local.get $a)))
      (local.set $c1 (v128.load offset=16 (local.get $a)))
      (local.set $c2 (v128.load offset=32 (local.get $a)))
      (local.set $c3 (v128.load offset=48 (local.get $a)))
      (v128.store offset=0 (local.get $out)
        (f32x4.add
          (f32x4.add
            (f32x4.add
              (f32x4.mul (local.get $c0) (v128.load32_splat offset=0 (local.get $b)))
              (f32x4.mul (local.get $c1) (v128.load32_splat offset=4 (local.get $b))))
            (f32x4.mul (local.get $c2) (v128.load32_splat offset=8 (local.get $b))))
          (f32x4.mul (local.get $c3) (v128.load32_splat offset=12 (local.get $b)))))
      (v128.store offset=16 (local.get $out)
        (f32x4.add
          (f32x4.add
            (f32x4.add
              (f32x4.mul (local.get $c0) (v128.load32_splat offset=16 (local.get $b)))
              (f32x4.mul (local.get $c1) (v128.load32_splat offset=20 (local.get $b))))
            (f32x4.mul (local.get $c2) (v128.load32_splat offset=24 (local.get $b))))
          (f32x4.mul (local.get $c3) (v128.load32_splat offset=28 (local.get $b)))))
      (v128.store offset=32 (local.get $out)
        (f32x4.add
          (f32x4.add
            (f32x4.add
              (f32x4.mul (local.get $c0) (v128.load32_splat offset=32 (local.get $b)))
              (f32x4.mul (local.get $c1) (v128.load32_splat offset=36 (local.get $b))))
            (f32x4.mul (local.get $c2) (v128.load32_splat offset=40 (local.get $b))))
          (f32x4.mul (local.get $c3) (v128.load32_splat offset=44 (local.get $b)))))
      (v128.store offset=48 (local.get $out)
        (f32x4.add
          (f32x4.add
            (f32x4.add
              (f32x4.mul (local.get $c0) (v128.load32_splat offset=48 (local.get $b)))
              (f32x4.mul (local.get $c1) (v128.load32_splat offset=52 (local.get $b))))
            (f32x4.mul (local.get $c2) (v128.load32_splat offset=56 (local.get $b))))
          (f32x4.mul (local.get $c3) (v128.load32_splat offset=60 (local.get $b)))))
      (local.set $a (i32.add (local.get $a) (local.get $as)))
      (local.set $b (i32.add (local.get $b) (local.get $bs)))
      (local.set $out (i32.add (local.get $out) (i32.const 64)))
      (br_if $next (local.tee $n (i32.sub (local.get $n) (i32.const 1))))))

  ;; out[i] = mat4.fromRotationTranslationScale(q[i], t[i], s[i]), 4 matrices an
  ;; iteration: the 4 quaternions transposed into lanes (x0 x1 x2 x3), (y…), (z…), (w…),
  ;; gl-matrix's terms computed for the 4 at once, each column transposed back, scaled
  ;; by its s component (splatted), lane 3 cleared to +0, and t stored as column 3 with
  ;; 1. $ss = 0 reuses one scale for every i. A last partial group of 4 computes all
  ;; 4 lanes (reading up to 48 bytes past the last quaternion, which the caller keeps
  ;; inside memory) but stores only its own matrices; t is read as 16 bytes (4 past).
  ;; Everything of a group is read before its first store: out must not overlap the
  ;; inputs.
  (func $compose (export "compose") (param $q i32) (param $t i32) (param $s i32) (param $ss i32) (param $out i32) (param $n i32)
    (local $a v128) (local $b v128) (local $c v128) (local $d v128)
    (local $X v128) (local $Y v128) (local $Z v128) (local $W v128)
    (local $X2 v128) (local $Y2 v128) (local $Z2 v128)
    (local $XX v128) (local $XY v128) (local $XZ v128) (local $YY v128) (local $YZ v128) (local $ZZ v128)
    (local $WX v128) (local $WY v128) (local $WZ v128)
    (local $r00 v128) (local $r01 v128) (local $r02 v128)
    (local $r10 v128) (local $r11 v128) (local $r12 v128)
    (local $r20 v128) (local $r21 v128) (local $r22 v128)
    (local $lo0 v128) (local $lo1 v128) (local $lo2 v128) (local $hi0 v128) (local $hi1 v128) (local $hi2 v128)
    (local $xyz v128) (local $one v128)
    (local.set $xyz (v128.const i32x4 -1 -1 -1 0))
    (local.set $one (f32x4.splat (f32.const 1)))
    (block $done
      (loop $next
        (br_if $done (i32.le_s (local.get $n) (i32.const 0)))
        (local.set $a (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (v128.load offset=0 (local.get $q)) (v128.load offset=16 (local.get $q))))
        (local.set $b (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (v128.load offset=32 (local.get $q)) (v128.load offset=48 (local.get $q))))
        (local.set $c (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (v128.load offset=0 (local.get $q)) (v128.load offset=16 (local.get $q))))
        (local.set $d (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (v128.load offset=32 (local.get $q)) (v128.load offset=48 (local.get $q))))
        (local.set $X (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $a) (local.get $b)))
        (local.set $Y (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $a) (local.get $b)))
        (local.set $Z (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $c) (local.get $d)))
        (local.set $W (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $c) (local.get $d)))
        (local.set $X2 (f32x4.add (local.get $X) (local.get $X)))
        (local.set $Y2 (f32x4.add (local.get $Y) (local.get $Y)))
        (local.set $Z2 (f32x4.add (local.get $Z) (local.get $Z)))
        (local.set $XX (f32x4.mul (local.get $X) (local.get $X2)))
        (local.set $XY (f32x4.mul (local.get $X) (local.get $Y2)))
        (local.set $XZ (f32x4.mul (local.get $X) (local.get $Z2)))
        (local.set $YY (f32x4.mul (local.get $Y) (local.get $Y2)))
        (local.set $YZ (f32x4.mul (local.get $Y) (local.get $Z2)))
        (local.set $ZZ (f32x4.mul (local.get $Z) (local.get $Z2)))
        (local.set $WX (f32x4.mul (local.get $W) (local.get $X2)))
        (local.set $WY (f32x4.mul (local.get $W) (local.get $Y2)))
        (local.set $WZ (f32x4.mul (local.get $W) (local.get $Z2)))
        (local.set $r00 (f32x4.sub (local.get $one) (f32x4.add (local.get $YY) (local.get $ZZ))))
        (local.set $r01 (f32x4.add (local.get $XY) (local.get $WZ)))
        (local.set $r02 (f32x4.sub (local.get $XZ) (local.get $WY)))
        (local.set $r10 (f32x4.sub (local.get $XY) (local.get $WZ)))
        (local.set $r11 (f32x4.sub (local.get $one) (f32x4.add (local.get $XX) (local.get $ZZ))))
        (local.set $r12 (f32x4.add (local.get $YZ) (local.get $WX)))
        (local.set $r20 (f32x4.add (local.get $XZ) (local.get $WY)))
        (local.set $r21 (f32x4.sub (local.get $YZ) (local.get $WX)))
        (local.set $r22 (f32x4.sub (local.get $one) (f32x4.add (local.get $XX) (local.get $YY))))
        ;; column j of matrix k: rows 0 and 1 from lo/hi (rows r_j0, r_j1 interleaved), row 2 from r_j2
        (local.set $lo0 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $r00) (local.get $r01)))
        (local.set $hi0 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $r00) (local.get $r01)))
        (local.set $lo1 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $r10) (local.get $r11)))
        (local.set $hi1 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $r10) (local.get $r11)))
        (local.set $lo2 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $r20) (local.get $r21)))
        (local.set $hi2 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $r20) (local.get $r21)))
        (v128.store offset=0 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 16 17 18 19 (local.get $lo0) (local.get $r02)) (v128.load32_splat offset=0 (local.get $s)))))
        (v128.store offset=16 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 16 17 18 19 (local.get $lo1) (local.get $r12)) (v128.load32_splat offset=4 (local.get $s)))))
        (v128.store offset=32 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 16 17 18 19 (local.get $lo2) (local.get $r22)) (v128.load32_splat offset=8 (local.get $s)))))
        (v128.store offset=48 (local.get $out) (i8x16.shuffle 0 1 2 3 4 5 6 7 8 9 10 11 16 17 18 19 (v128.load offset=0 (local.get $t)) (local.get $one)))
        (local.set $s (i32.add (local.get $s) (local.get $ss)))
        (if (i32.gt_s (local.get $n) (i32.const 1))
          (then
            (v128.store offset=64 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 8 9 10 11 12 13 14 15 20 21 22 23 20 21 22 23 (local.get $lo0) (local.get $r02)) (v128.load32_splat offset=0 (local.get $s)))))
            (v128.store offset=80 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 8 9 10 11 12 13 14 15 20 21 22 23 20 21 22 23 (local.get $lo1) (local.get $r12)) (v128.load32_splat offset=4 (local.get $s)))))
            (v128.store offset=96 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 8 9 10 11 12 13 14 15 20 21 22 23 20 21 22 23 (local.get $lo2) (local.get $r22)) (v128.load32_splat offset=8 (local.get $s)))))
            (v128.store offset=112 (local.get $out) (i8x16.shuffle 0 1 2 3 4 5 6 7 8 9 10 11 16 17 18 19 (v128.load offset=12 (local.get $t)) (local.get $one)))
            (local.set $s (i32.add (local.get $s) (local.get $ss)))))
        (if (i32.gt_s (local.get $n) (i32.const 2))
          (then
            (v128.store offset=128 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 24 25 26 27 (local.get $hi0) (local.get $r02)) (v128.load32_splat offset=0 (local.get $s)))))
            (v128.store offset=144 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 24 25 26 27 (local.get $hi1) (local.get $r12)) (v128.load32_splat offset=4 (local.get $s)))))
            (v128.store offset=160 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 24 25 26 27 (local.get $hi2) (local.get $r22)) (v128.load32_splat offset=8 (local.get $s)))))
            (v128.store offset=176 (local.get $out) (i8x16.shuffle 0 1 2 3 4 5 6 7 8 9 10 11 16 17 18 19 (v128.load offset=24 (local.get $t)) (local.get $one)))
            (local.set $s (i32.add (local.get $s) (local.get $ss)))))
        (if (i32.gt_s (local.get $n) (i32.const 3))
          (then
            (v128.store offset=192 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 8 9 10 11 12 13 14 15 28 29 30 31 28 29 30 31 (local.get $hi0) (local.get $r02)) (v128.load32_splat offset=0 (local.get $s)))))
            (v128.store offset=208 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 8 9 10 11 12 13 14 15 28 29 30 31 28 29 30 31 (local.get $hi1) (local.get $r12)) (v128.load32_splat offset=4 (local.get $s)))))
            (v128.store offset=224 (local.get $out) (v128.and (local.get $xyz) (f32x4.mul (i8x16.shuffle 8 9 10 11 12 13 14 15 28 29 30 31 28 29 30 31 (local.get $hi2) (local.get $r22)) (v128.load32_splat offset=8 (local.get $s)))))
            (v128.store offset=240 (local.get $out) (i8x16.shuffle 0 1 2 3 4 5 6 7 8 9 10 11 16 17 18 19 (v128.load offset=36 (local.get $t)) (local.get $one)))
            (local.set $s (i32.add (local.get $s) (local.get $ss)))))
        (local.set $q (i32.add (local.get $q) (i32.const 64)))
        (local.set $t (i32.add (local.get $t) (i32.const 48)))
        (local.set $out (i32.add (local.get $out) (i32.const 256)))
        (local.set $n (i32.sub (local.get $n) (i32.const 4)))
        (br $next))))

;; world[i] = world[parents[i]] · local[i] (mat4.multiply), or local[i] (mat4.copy)
  ;; where parents[i] (an i32) is not in [0, i): a root, and any parent index that does
  ;; not come before its child, so nothing is read that this call has not written.
  ;; Nodes $i to $n - 1; the addresses are those of node 0. world must not overlap local.
  (func $world (export "world") (param $local i32) (param $parents i32) (param $world i32) (param $i i32) (param $n i32)
    (local $p i32) (local $l i32) (local $w i32) (local $pw i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $c3 v128)
    (block $done
      (loop $next
        (br_if $done (i32.ge_u (local.get $i) (local.get $n)))
        (local.set $p (i32.load (i32.add (local.get $parents) (i32.shl (local.get $i) (i32.const 2)))))
        (local.set $l (i32.add (local.get $local) (i32.shl (local.get $i) (i32.const 6))))
        (local.set $w (i32.add (local.get $world) (i32.shl (local.get $i) (i32.const 6))))
        (if (i32.lt_u (local.get $p) (local.get $i))
          (then
            ;; $multiply's arithmetic, inline (a call per node measured slower)
            (local.set $pw (i32.add (local.get $world) (i32.shl (local.get $p) (i32.const 6))))
            (local.set $c0 (v128.load offset=0 (local.get $pw)))
            (local.set $c1 (v128.load offset=16 (local.get $pw)))
            (local.set $c2 (v128.load offset=32 (local.get $pw)))
            (local.set $c3 (v128.load offset=48 (local.get $pw)))
            (v128.store offset=0 (local.get $w)
              (f32x4.add
                (f32x4.add
                  (f32x4.add
                    (f32x4.mul (local.get $c0) (v128.load32_splat offset=0 (local.get $l)))
                    (f32x4.mul (local.get $c1) (v128.load32_splat offset=4 (local.get $l))))
                  (f32x4.mul (local.get $c2) (v128.load32_splat offset=8 (local.get $l))))
                (f32x4.mul (local.get $c3) (v128.load32_splat offset=12 (local.get $l)))))
            (v128.store offset=16 (local.get $w)
              (f32x4.add
                (f32x4.add
                  (f32x4.add
                    (f32x4.mul (local.get $c0) (v128.load32_splat offset=16 (local.get $l)))
                    (f32x4.mul (local.get $c1) (v128.load32_splat offset=20 (local.get $l))))
                  (f32x4.mul (local.get $c2) (v128.load32_splat offset=24 (local.get $l))))
                (f32x4.mul (local.get $c3) (v128.load32_splat offset=28 (local.get $l)))))
            (v128.store offset=32 (local.get $w)
              (f32x4.add
                (f32x4.add
                  (f32x4.add
                    (f32x4.mul (local.get $c0) (v128.load32_splat offset=32 (local.get $l)))
                    (f32x4.mul (local.get $c1) (v128.load32_splat offset=36 (local.get $l))))
                  (f32x4.mul (local.get $c2) (v128.load32_splat offset=40 (local.get $l))))
                (f32x4.mul (local.get $c3) (v128.load32_splat offset=44 (local.get $l)))))
            (v128.store offset=48 (local.get $w)
              (f32x4.add
                (f32x4.add
                  (f32x4.add
                    (f32x4.mul (local.get $c0) (v128.load32_splat offset=48 (local.get $l)))
                    (f32x4.mul (local.get $c1) (v128.load32_splat offset=52 (local.get $l))))
                  (f32x4.mul (local.get $c2) (v128.load32_splat offset=56 (local.get $l))))
                (f32x4.mul (local.get $c3) (v128.load32_splat offset=60 (local.get $l))))))
          (else
            (v128.store offset=0 (local.get $w) (v128.load offset=0 (local.get $l)))
            (v128.store offset=16 (local.get $w) (v128.load offset=16 (local.get $l)))
            (v128.store offset=32 (local.get $w) (v128.load offset=32 (local.get $l)))
            (v128.store offset=48 (local.get $w) (v128.load offset=48 (local.get $l)))))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br $next))))

  ;; local[i] = compose(q[i], t[i], s[i]), then world[i] as $world, 64 nodes at a time
  ;; (so each block's local matrices are still in cache for the second step).
  (func (export "worldTRS") (param $q i32) (param $t i32) (param $s i32) (param $local i32) (param $parents i32) (param $world i32) (param $n i32)
    (local $i i32) (local $m i32)
    (block $done
      (loop $next
        (br_if $done (i32.ge_u (local.get $i) (local.get $n)))
        (local.set $m (i32.sub (local.get $n) (local.get $i)))
        (if (i32.gt_u (local.get $m) (i32.const 64)) (then (local.set $m (i32.const 64))))
        (call $compose
          (i32.add (local.get $q) (i32.shl (local.get $i) (i32.const 4)))
          (i32.add (local.get $t) (i32.mul (local.get $i) (i32.const 12)))
          (i32.add (local.get $s) (i32.mul (local.get $i) (i32.const 12))) (i32.const 12)
          (i32.add (local.get $local) (i32.shl (local.get $i) (i32.const 6)))
          (local.get $m))
        (call $world (local.get $local) (local.get $parents) (local.get $world) (local.get $i)
          (i32.add (local.get $i) (local.get $m)))
        (local.set $i (i32.add (local.get $i) (local.get $m)))
        (br $next))))
