;; glmx batch kernels: WebAssembly SIMD (f32x4) transforms of flat vertex arrays.
;;
;; Module fields only: scripts/build-wasm.mjs joins the .wat files of src/batch/ into
;; one module (after the memory import) and embeds it in src/batch/wasm.generated.ts;
;; edit this file, then run `node scripts/build-wasm.mjs` (test/batch.test.ts fails
;; until the two agree).
;;
;; Memory (bytes): 0..63 hold four f32x4 columns c0 c1 c2 c3, a mat4's 16 floats in
;; column-major order (for normals: the normal matrix's columns, lane 3 ignored).
;; src/batch/backend.ts owns everything from byte 64 on.
;;
;; A kernel takes byte addresses and byte strides. Each vector is read whole before
;; anything of it is written, and only its own 12 (vec3) or 16 (vec4) bytes are
;; written, so dst may equal src (in place) and interleaved attributes stay as they
;; were. The *Packed kernels work in place on tightly packed vec3s (stride 12), where
;; the bytes after a point are the next point's: pointsAffinePacked writes each point as
;; 16 bytes once the next point is read (the last one as 12), the others read 4 points
;; (48 bytes), then write those 48 bytes with 3 16-byte stores.
;;
;; Every component is ((c0*x + c1*y) + c2*z) + c3, rounded to float32 after each
;; operation, in the order of gl-matrix's expression (which gl-matrix evaluates in
;; float64 and rounds once on store); points by a projective matrix are then multiplied
;; by 1 / w, where gl-matrix divides by w.

  ;; Points by an affine matrix (last row 0 0 0 1): w is 1, nothing to divide.
  (func $pointsAffine (export "pointsAffine") (param $src i32) (param $dst i32) (param $n i32) (param $stride i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $c3 v128) (local $r v128)
    (local.set $c0 (v128.load offset=0 (i32.const 0)))
    (local.set $c1 (v128.load offset=16 (i32.const 0)))
    (local.set $c2 (v128.load offset=32 (i32.const 0)))
    (local.set $c3 (v128.load offset=48 (i32.const 0)))
    (if (i32.gt_s (local.get $n) (i32.const 0))
      (then
        (loop $next
          (local.set $r
            (f32x4.add
              (f32x4.add
                (f32x4.add
                  (f32x4.mul (local.get $c0) (v128.load32_splat offset=0 (local.get $src)))
                  (f32x4.mul (local.get $c1) (v128.load32_splat offset=4 (local.get $src))))
                (f32x4.mul (local.get $c2) (v128.load32_splat offset=8 (local.get $src))))
              (local.get $c3)))
          (v128.store64_lane offset=0 0 (local.get $dst) (local.get $r))
          (v128.store32_lane offset=8 2 (local.get $dst) (local.get $r))
          (local.set $src (i32.add (local.get $src) (local.get $stride)))
          (local.set $dst (i32.add (local.get $dst) (local.get $stride)))
          (br_if $next (local.tee $n (i32.sub (local.get $n) (i32.const 1))))))))

  ;; pointsAffine in place on packed vec3s: each point's x, y and z splatted, r = (X, Y, Z,
  ;; junk) stored whole (16 bytes), which puts junk on the next point's x, so the next
  ;; point is loaded before each store and the last point is stored as 12 bytes. No
  ;; shuffles, 6 float ops a point (the lanes version, gathering 4 points with shuffles,
  ;; needs 9 shuffles for 18 float ops; kernel alone on the bench's machine, ns/point:
  ;; 0.97 against 1.04). The same operations per point as pointsAffine: the same bits.
  (func (export "pointsAffinePacked") (param $p i32) (param $n i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $c3 v128) (local $r v128)
    (local $x v128) (local $y v128) (local $z v128)
    (if (i32.le_s (local.get $n) (i32.const 0)) (then (return)))
    (local.set $c0 (v128.load offset=0 (i32.const 0)))
    (local.set $c1 (v128.load offset=16 (i32.const 0)))
    (local.set $c2 (v128.load offset=32 (i32.const 0)))
    (local.set $c3 (v128.load offset=48 (i32.const 0)))
    (local.set $x (v128.load32_splat offset=0 (local.get $p)))
    (local.set $y (v128.load32_splat offset=4 (local.get $p)))
    (local.set $z (v128.load32_splat offset=8 (local.get $p)))
    ;; 8 points an iteration while a 9th follows (8 measured ~7% faster than 4)
    (block $done
      (loop $next
        (br_if $done (i32.le_s (local.get $n) (i32.const 8)))
        (local.set $r (f32x4.add (f32x4.add (f32x4.add (f32x4.mul (local.get $c0) (local.get $x)) (f32x4.mul (local.get $c1) (local.get $y))) (f32x4.mul (local.get $c2) (local.get $z))) (local.get $c3)))
        (local.set $x (v128.load32_splat offset=12 (local.get $p)))
        (local.set $y (v128.load32_splat offset=16 (local.get $p)))
        (local.set $z (v128.load32_splat offset=20 (local.get $p)))
        (v128.store offset=0 (local.get $p) (local.get $r))
        (local.set $r (f32x4.add (f32x4.add (f32x4.add (f32x4.mul (local.get $c0) (local.get $x)) (f32x4.mul (local.get $c1) (local.get $y))) (f32x4.mul (local.get $c2) (local.get $z))) (local.get $c3)))
        (local.set $x (v128.load32_splat offset=24 (local.get $p)))
        (local.set $y (v128.load32_splat offset=28 (local.get $p)))
        (local.set $z (v128.load32_splat offset=32 (local.get $p)))
        (v128.store offset=12 (local.get $p) (local.get $r))
        (local.set $r (f32x4.add (f32x4.add (f32x4.add (f32x4.mul (local.get $c0) (local.get $x)) (f32x4.mul (local.get $c1) (local.get $y))) (f32x4.mul (local.get $c2) (local.get $z))) (local.get $c3)))
        (local.set $x (v128.load32_splat offset=36 (local.get $p)))
        (local.set $y (v128.load32_splat offset=40 (local.get $p)))
        (local.set $z (v128.load32_splat offset=44 (local.get $p)))
        (v128.store offset=24 (local.get $p) (local.get $r))
        (local.set $r (f32x4.add (f32x4.add (f32x4.add (f32x4.mul (local.get $c0) (local.get $x)) (f32x4.mul (local.get $c1) (local.get $y))) (f32x4.mul (local.get $c2) (local.get $z))) (local.get $c3)))
        (local.set $x (v128.load32_splat offset=48 (local.get $p)))
        (local.set $y (v128.load32_splat offset=52 (local.get $p)))
        (local.set $z (v128.load32_splat offset=56 (local.get $p)))
        (v128.store offset=36 (local.get $p) (local.get $r))
        (local.set $r (f32x4.add (f32x4.add (f32x4.add (f32x4.mul (local.get $c0) (local.get $x)) (f32x4.mul (local.get $c1) (local.get $y))) (f32x4.mul (local.get $c2) (local.get $z))) (local.get $c3)))
        (local.set $x (v128.load32_splat offset=60 (local.get $p)))
        (local.set $y (v128.load32_splat offset=64 (local.get $p)))
        (local.set $z (v128.load32_splat offset=68 (local.get $p)))
        (v128.store offset=48 (local.get $p) (local.get $r))
        (local.set $r (f32x4.add (f32x4.add (f32x4.add (f32x4.mul (local.get $c0) (local.get $x)) (f32x4.mul (local.get $c1) (local.get $y))) (f32x4.mul (local.get $c2) (local.get $z))) (local.get $c3)))
        (local.set $x (v128.load32_splat offset=72 (local.get $p)))
        (local.set $y (v128.load32_splat offset=76 (local.get $p)))
        (local.set $z (v128.load32_splat offset=80 (local.get $p)))
        (v128.store offset=60 (local.get $p) (local.get $r))
        (local.set $r (f32x4.add (f32x4.add (f32x4.add (f32x4.mul (local.get $c0) (local.get $x)) (f32x4.mul (local.get $c1) (local.get $y))) (f32x4.mul (local.get $c2) (local.get $z))) (local.get $c3)))
        (local.set $x (v128.load32_splat offset=84 (local.get $p)))
        (local.set $y (v128.load32_splat offset=88 (local.get $p)))
        (local.set $z (v128.load32_splat offset=92 (local.get $p)))
        (v128.store offset=72 (local.get $p) (local.get $r))
        (local.set $r (f32x4.add (f32x4.add (f32x4.add (f32x4.mul (local.get $c0) (local.get $x)) (f32x4.mul (local.get $c1) (local.get $y))) (f32x4.mul (local.get $c2) (local.get $z))) (local.get $c3)))
        (local.set $x (v128.load32_splat offset=96 (local.get $p)))
        (local.set $y (v128.load32_splat offset=100 (local.get $p)))
        (local.set $z (v128.load32_splat offset=104 (local.get $p)))
        (v128.store offset=84 (local.get $p) (local.get $r))
        (local.set $p (i32.add (local.get $p) (i32.const 96)))
        (local.set $n (i32.sub (local.get $n) (i32.const 8)))
        (br $next)))
    ;; then one at a time while another follows
    (block $done1
      (loop $next1
        (br_if $done1 (i32.le_s (local.get $n) (i32.const 1)))
        (local.set $r (f32x4.add (f32x4.add (f32x4.add (f32x4.mul (local.get $c0) (local.get $x)) (f32x4.mul (local.get $c1) (local.get $y))) (f32x4.mul (local.get $c2) (local.get $z))) (local.get $c3)))
        (local.set $x (v128.load32_splat offset=12 (local.get $p)))
        (local.set $y (v128.load32_splat offset=16 (local.get $p)))
        (local.set $z (v128.load32_splat offset=20 (local.get $p)))
        (v128.store (local.get $p) (local.get $r))
        (local.set $p (i32.add (local.get $p) (i32.const 12)))
        (local.set $n (i32.sub (local.get $n) (i32.const 1)))
        (br $next1)))
    ;; the last point: its own 12 bytes only
    (local.set $r (f32x4.add (f32x4.add (f32x4.add (f32x4.mul (local.get $c0) (local.get $x)) (f32x4.mul (local.get $c1) (local.get $y))) (f32x4.mul (local.get $c2) (local.get $z))) (local.get $c3)))
    (v128.store64_lane offset=0 0 (local.get $p) (local.get $r))
    (v128.store32_lane offset=8 2 (local.get $p) (local.get $r)))

  ;; Points by any matrix, as vec3.transformMat4 but with a reciprocal: (X, Y, Z) * (1 / w)
  ;; with w = W || 1. That is one more rounding than a divide (within WASM_MAX_ULPS), and
  ;; what lets pointsProjectivePacked divide once per 4 points instead of 3 times.
  (func $pointsProjective (export "pointsProjective") (param $src i32) (param $dst i32) (param $n i32) (param $stride i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $c3 v128) (local $r v128) (local $w v128)
    (local $one v128) (local $zero v128)
    (local.set $c0 (v128.load offset=0 (i32.const 0)))
    (local.set $c1 (v128.load offset=16 (i32.const 0)))
    (local.set $c2 (v128.load offset=32 (i32.const 0)))
    (local.set $c3 (v128.load offset=48 (i32.const 0)))
    (local.set $one (f32x4.splat (f32.const 1)))
    (local.set $zero (f32x4.splat (f32.const 0)))
    (if (i32.gt_s (local.get $n) (i32.const 0))
      (then
        (loop $next
          ;; r = (X, Y, Z, W)
          (local.set $r
            (f32x4.add
              (f32x4.add
                (f32x4.add
                  (f32x4.mul (local.get $c0) (v128.load32_splat offset=0 (local.get $src)))
                  (f32x4.mul (local.get $c1) (v128.load32_splat offset=4 (local.get $src))))
                (f32x4.mul (local.get $c2) (v128.load32_splat offset=8 (local.get $src))))
              (local.get $c3)))
          (local.set $w
            (i8x16.shuffle 12 13 14 15 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $r) (local.get $r)))
          ;; r * (1 / (W || 1)): |W| > 0 is false exactly for 0, -0 and NaN
          (local.set $r
            (f32x4.mul (local.get $r)
              (f32x4.div (local.get $one)
                (v128.bitselect (local.get $w) (local.get $one)
                  (f32x4.gt (f32x4.abs (local.get $w)) (local.get $zero))))))
          (v128.store64_lane offset=0 0 (local.get $dst) (local.get $r))
          (v128.store32_lane offset=8 2 (local.get $dst) (local.get $r))
          (local.set $src (i32.add (local.get $src) (local.get $stride)))
          (local.set $dst (i32.add (local.get $dst) (local.get $stride)))
          (br_if $next (local.tee $n (i32.sub (local.get $n) (i32.const 1))))))))

  ;; pointsProjective in place on packed vec3s, 4 at a time, as lanes (as
  ;; pointsAffinePacked; the same bits as pointsProjective), software-pipelined: each
  ;; iteration loads and gathers the next group before it stores the current one, which
  ;; takes the loads and shuffles off the long chain to the divide. Kernel alone on the
  ;; bench's machine, ns/point: 2.15; as lanes with 3 divides 2.55 (2.42 pipelined); the
  ;; earlier one point per vector with 4 divides 2.72.
  (func (export "pointsProjectivePacked") (param $p i32) (param $n i32)
    (local $m0 v128) (local $m1 v128) (local $m2 v128) (local $m3 v128)
    (local $m4 v128) (local $m5 v128) (local $m6 v128) (local $m7 v128)
    (local $m8 v128) (local $m9 v128) (local $m10 v128) (local $m11 v128)
    (local $m12 v128) (local $m13 v128) (local $m14 v128) (local $m15 v128)
    (local $x v128) (local $y v128) (local $z v128) (local $X v128) (local $Y v128) (local $Z v128)
    (local $r v128) (local $u v128) (local $v v128) (local $w v128) (local $one v128) (local $zero v128)
    (local.set $m0 (v128.load32_splat offset=0 (i32.const 0)))
    (local.set $m1 (v128.load32_splat offset=4 (i32.const 0)))
    (local.set $m2 (v128.load32_splat offset=8 (i32.const 0)))
    (local.set $m3 (v128.load32_splat offset=12 (i32.const 0)))
    (local.set $m4 (v128.load32_splat offset=16 (i32.const 0)))
    (local.set $m5 (v128.load32_splat offset=20 (i32.const 0)))
    (local.set $m6 (v128.load32_splat offset=24 (i32.const 0)))
    (local.set $m7 (v128.load32_splat offset=28 (i32.const 0)))
    (local.set $m8 (v128.load32_splat offset=32 (i32.const 0)))
    (local.set $m9 (v128.load32_splat offset=36 (i32.const 0)))
    (local.set $m10 (v128.load32_splat offset=40 (i32.const 0)))
    (local.set $m11 (v128.load32_splat offset=44 (i32.const 0)))
    (local.set $m12 (v128.load32_splat offset=48 (i32.const 0)))
    (local.set $m13 (v128.load32_splat offset=52 (i32.const 0)))
    (local.set $m14 (v128.load32_splat offset=56 (i32.const 0)))
    (local.set $m15 (v128.load32_splat offset=60 (i32.const 0)))
    (local.set $one (f32x4.splat (f32.const 1)))
    (local.set $zero (f32x4.splat (f32.const 0)))
    (if (i32.ge_s (local.get $n) (i32.const 4))
      (then
        (local.set $x
          (i8x16.shuffle 0 1 2 3 12 13 14 15 16 17 18 19 28 29 30 31
            (v128.load offset=0 (local.get $p)) (v128.load offset=24 (local.get $p))))
        (local.set $y
          (i8x16.shuffle 0 1 2 3 12 13 14 15 16 17 18 19 28 29 30 31
            (v128.load offset=4 (local.get $p)) (v128.load offset=28 (local.get $p))))
        (local.set $z
          (i8x16.shuffle 0 1 2 3 12 13 14 15 16 17 18 19 28 29 30 31
            (v128.load offset=8 (local.get $p)) (v128.load offset=32 (local.get $p))))
        (block $last
          (loop $next
            (br_if $last (i32.lt_s (local.get $n) (i32.const 8)))
            ;; r = 1 / (W || 1)
            (local.set $r (f32x4.add
                (f32x4.add
                  (f32x4.add (f32x4.mul (local.get $m3) (local.get $x)) (f32x4.mul (local.get $m7) (local.get $y)))
                  (f32x4.mul (local.get $m11) (local.get $z)))
                (local.get $m15)))
            (local.set $r
              (f32x4.div (local.get $one)
                (v128.bitselect (local.get $r) (local.get $one)
                  (f32x4.gt (f32x4.abs (local.get $r)) (local.get $zero)))))
            (local.set $X (f32x4.mul (f32x4.add
                (f32x4.add
                  (f32x4.add (f32x4.mul (local.get $m0) (local.get $x)) (f32x4.mul (local.get $m4) (local.get $y)))
                  (f32x4.mul (local.get $m8) (local.get $z)))
                (local.get $m12)) (local.get $r)))
            (local.set $Y (f32x4.mul (f32x4.add
                (f32x4.add
                  (f32x4.add (f32x4.mul (local.get $m1) (local.get $x)) (f32x4.mul (local.get $m5) (local.get $y)))
                  (f32x4.mul (local.get $m9) (local.get $z)))
                (local.get $m13)) (local.get $r)))
            (local.set $Z (f32x4.mul (f32x4.add
                (f32x4.add
                  (f32x4.add (f32x4.mul (local.get $m2) (local.get $x)) (f32x4.mul (local.get $m6) (local.get $y)))
                  (f32x4.mul (local.get $m10) (local.get $z)))
                (local.get $m14)) (local.get $r)))
            ;; the next group's loads come before this group's stores
            (local.set $x
              (i8x16.shuffle 0 1 2 3 12 13 14 15 16 17 18 19 28 29 30 31
                (v128.load offset=48 (local.get $p)) (v128.load offset=72 (local.get $p))))
            (local.set $y
              (i8x16.shuffle 0 1 2 3 12 13 14 15 16 17 18 19 28 29 30 31
                (v128.load offset=52 (local.get $p)) (v128.load offset=76 (local.get $p))))
            (local.set $z
              (i8x16.shuffle 0 1 2 3 12 13 14 15 16 17 18 19 28 29 30 31
                (v128.load offset=56 (local.get $p)) (v128.load offset=80 (local.get $p))))
            ;; back to xyz order, stored over the group just computed
            (local.set $u (i8x16.shuffle 0 1 2 3 8 9 10 11 16 17 18 19 24 25 26 27 (local.get $X) (local.get $Y)))
            (local.set $v (i8x16.shuffle 0 1 2 3 8 9 10 11 20 21 22 23 28 29 30 31 (local.get $Z) (local.get $X)))
            (local.set $w (i8x16.shuffle 4 5 6 7 12 13 14 15 20 21 22 23 28 29 30 31 (local.get $Y) (local.get $Z)))
            (v128.store offset=0 (local.get $p) (i8x16.shuffle 0 1 2 3 8 9 10 11 16 17 18 19 24 25 26 27 (local.get $u) (local.get $v)))
            (v128.store offset=16 (local.get $p) (i8x16.shuffle 0 1 2 3 8 9 10 11 20 21 22 23 28 29 30 31 (local.get $w) (local.get $u)))
            (v128.store offset=32 (local.get $p) (i8x16.shuffle 4 5 6 7 12 13 14 15 20 21 22 23 28 29 30 31 (local.get $v) (local.get $w)))
            (local.set $p (i32.add (local.get $p) (i32.const 48)))
            (local.set $n (i32.sub (local.get $n) (i32.const 4)))
            (br $next)))
        ;; r = 1 / (W || 1)
        (local.set $r (f32x4.add
            (f32x4.add
              (f32x4.add (f32x4.mul (local.get $m3) (local.get $x)) (f32x4.mul (local.get $m7) (local.get $y)))
              (f32x4.mul (local.get $m11) (local.get $z)))
            (local.get $m15)))
        (local.set $r
          (f32x4.div (local.get $one)
            (v128.bitselect (local.get $r) (local.get $one)
              (f32x4.gt (f32x4.abs (local.get $r)) (local.get $zero)))))
        (local.set $X (f32x4.mul (f32x4.add
            (f32x4.add
              (f32x4.add (f32x4.mul (local.get $m0) (local.get $x)) (f32x4.mul (local.get $m4) (local.get $y)))
              (f32x4.mul (local.get $m8) (local.get $z)))
            (local.get $m12)) (local.get $r)))
        (local.set $Y (f32x4.mul (f32x4.add
            (f32x4.add
              (f32x4.add (f32x4.mul (local.get $m1) (local.get $x)) (f32x4.mul (local.get $m5) (local.get $y)))
              (f32x4.mul (local.get $m9) (local.get $z)))
            (local.get $m13)) (local.get $r)))
        (local.set $Z (f32x4.mul (f32x4.add
            (f32x4.add
              (f32x4.add (f32x4.mul (local.get $m2) (local.get $x)) (f32x4.mul (local.get $m6) (local.get $y)))
              (f32x4.mul (local.get $m10) (local.get $z)))
            (local.get $m14)) (local.get $r)))
        ;; back to xyz order, stored over the group just computed
        (local.set $u (i8x16.shuffle 0 1 2 3 8 9 10 11 16 17 18 19 24 25 26 27 (local.get $X) (local.get $Y)))
        (local.set $v (i8x16.shuffle 0 1 2 3 8 9 10 11 20 21 22 23 28 29 30 31 (local.get $Z) (local.get $X)))
        (local.set $w (i8x16.shuffle 4 5 6 7 12 13 14 15 20 21 22 23 28 29 30 31 (local.get $Y) (local.get $Z)))
        (v128.store offset=0 (local.get $p) (i8x16.shuffle 0 1 2 3 8 9 10 11 16 17 18 19 24 25 26 27 (local.get $u) (local.get $v)))
        (v128.store offset=16 (local.get $p) (i8x16.shuffle 0 1 2 3 8 9 10 11 20 21 22 23 28 29 30 31 (local.get $w) (local.get $u)))
        (v128.store offset=32 (local.get $p) (i8x16.shuffle 4 5 6 7 12 13 14 15 20 21 22 23 28 29 30 31 (local.get $v) (local.get $w)))
        (local.set $p (i32.add (local.get $p) (i32.const 48)))
        (local.set $n (i32.sub (local.get $n) (i32.const 4)))))
    (call $pointsProjective (local.get $p) (local.get $p) (local.get $n) (i32.const 12)))

  ;; Directions by the upper-left 3x3 (c3 unused): (c0*x + c1*y) + c2*z.
  (func $vectors (export "vectors") (param $src i32) (param $dst i32) (param $n i32) (param $stride i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $r v128)
    (local.set $c0 (v128.load offset=0 (i32.const 0)))
    (local.set $c1 (v128.load offset=16 (i32.const 0)))
    (local.set $c2 (v128.load offset=32 (i32.const 0)))
    (if (i32.gt_s (local.get $n) (i32.const 0))
      (then
        (loop $next
          (local.set $r
            (f32x4.add
              (f32x4.add
                (f32x4.mul (local.get $c0) (v128.load32_splat offset=0 (local.get $src)))
                (f32x4.mul (local.get $c1) (v128.load32_splat offset=4 (local.get $src))))
              (f32x4.mul (local.get $c2) (v128.load32_splat offset=8 (local.get $src)))))
          (v128.store64_lane offset=0 0 (local.get $dst) (local.get $r))
          (v128.store32_lane offset=8 2 (local.get $dst) (local.get $r))
          (local.set $src (i32.add (local.get $src) (local.get $stride)))
          (local.set $dst (i32.add (local.get $dst) (local.get $stride)))
          (br_if $next (local.tee $n (i32.sub (local.get $n) (i32.const 1))))))))

  ;; vectors in place on packed vec3s, 4 at a time, as lanes (as pointsAffinePacked,
  ;; without the translation; the same bits as vectors): 0.90 against 1.03 ns/point.
  (func (export "vectorsPacked") (param $p i32) (param $n i32)
    (local $m0 v128) (local $m1 v128) (local $m2 v128) (local $m4 v128)
    (local $m5 v128) (local $m6 v128) (local $m8 v128) (local $m9 v128)
    (local $m10 v128)
    (local $x v128) (local $y v128) (local $z v128) (local $X v128) (local $Y v128) (local $Z v128)
    (local $u v128) (local $v v128) (local $w v128)
    (local.set $m0 (v128.load32_splat offset=0 (i32.const 0)))
    (local.set $m1 (v128.load32_splat offset=4 (i32.const 0)))
    (local.set $m2 (v128.load32_splat offset=8 (i32.const 0)))
    (local.set $m4 (v128.load32_splat offset=16 (i32.const 0)))
    (local.set $m5 (v128.load32_splat offset=20 (i32.const 0)))
    (local.set $m6 (v128.load32_splat offset=24 (i32.const 0)))
    (local.set $m8 (v128.load32_splat offset=32 (i32.const 0)))
    (local.set $m9 (v128.load32_splat offset=36 (i32.const 0)))
    (local.set $m10 (v128.load32_splat offset=40 (i32.const 0)))
    (block $done
      (loop $next
        (br_if $done (i32.lt_s (local.get $n) (i32.const 4)))
        ;; x = (x0 x1 x2 x3) from (x0 y0 z0 x1) at 0 and (x2 y2 z2 x3) at 24; y, z likewise at 4, 8
        (local.set $x
          (i8x16.shuffle 0 1 2 3 12 13 14 15 16 17 18 19 28 29 30 31
            (v128.load offset=0 (local.get $p)) (v128.load offset=24 (local.get $p))))
        (local.set $y
          (i8x16.shuffle 0 1 2 3 12 13 14 15 16 17 18 19 28 29 30 31
            (v128.load offset=4 (local.get $p)) (v128.load offset=28 (local.get $p))))
        (local.set $z
          (i8x16.shuffle 0 1 2 3 12 13 14 15 16 17 18 19 28 29 30 31
            (v128.load offset=8 (local.get $p)) (v128.load offset=32 (local.get $p))))
        (local.set $X (f32x4.add
            (f32x4.add (f32x4.mul (local.get $m0) (local.get $x)) (f32x4.mul (local.get $m4) (local.get $y)))
            (f32x4.mul (local.get $m8) (local.get $z))))
        (local.set $Y (f32x4.add
            (f32x4.add (f32x4.mul (local.get $m1) (local.get $x)) (f32x4.mul (local.get $m5) (local.get $y)))
            (f32x4.mul (local.get $m9) (local.get $z))))
        (local.set $Z (f32x4.add
            (f32x4.add (f32x4.mul (local.get $m2) (local.get $x)) (f32x4.mul (local.get $m6) (local.get $y)))
            (f32x4.mul (local.get $m10) (local.get $z))))
        ;; back to xyz order: u = (X0 X2 Y0 Y2), v = (Z0 Z2 X1 X3), w = (Y1 Y3 Z1 Z3)
        (local.set $u (i8x16.shuffle 0 1 2 3 8 9 10 11 16 17 18 19 24 25 26 27 (local.get $X) (local.get $Y)))
        (local.set $v (i8x16.shuffle 0 1 2 3 8 9 10 11 20 21 22 23 28 29 30 31 (local.get $Z) (local.get $X)))
        (local.set $w (i8x16.shuffle 4 5 6 7 12 13 14 15 20 21 22 23 28 29 30 31 (local.get $Y) (local.get $Z)))
        ;; (X0 Y0 Z0 X1), (Y1 Z1 X2 Y2), (Z2 X3 Y3 Z3)
        (v128.store offset=0 (local.get $p) (i8x16.shuffle 0 1 2 3 8 9 10 11 16 17 18 19 24 25 26 27 (local.get $u) (local.get $v)))
        (v128.store offset=16 (local.get $p) (i8x16.shuffle 0 1 2 3 8 9 10 11 20 21 22 23 28 29 30 31 (local.get $w) (local.get $u)))
        (v128.store offset=32 (local.get $p) (i8x16.shuffle 4 5 6 7 12 13 14 15 20 21 22 23 28 29 30 31 (local.get $v) (local.get $w)))
        (local.set $p (i32.add (local.get $p) (i32.const 48)))
        (local.set $n (i32.sub (local.get $n) (i32.const 4)))
        (br $next)))
    (call $vectors (local.get $p) (local.get $p) (local.get $n) (i32.const 12)))

  ;; Normals: c0 c1 c2 are the normal matrix's columns; v = c0*x + c1*y + c2*z, then
  ;; v * len with len = s > 0 ? 1 / sqrt(s) : s, s = (vx*vx + vy*vy) + vz*vz, as
  ;; vec3.normalize (a zero v stays zero).
  (func (export "normals") (param $src i32) (param $dst i32) (param $n i32) (param $stride i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $v v128) (local $s v128)
    (local $xyz v128) (local $one v128) (local $zero v128)
    (local.set $c0 (v128.load offset=0 (i32.const 0)))
    (local.set $c1 (v128.load offset=16 (i32.const 0)))
    (local.set $c2 (v128.load offset=32 (i32.const 0)))
    (local.set $xyz (v128.const i32x4 -1 -1 -1 0))
    (local.set $one (f32x4.splat (f32.const 1)))
    (local.set $zero (f32x4.splat (f32.const 0)))
    (if (i32.gt_s (local.get $n) (i32.const 0))
      (then
        (loop $next
          ;; v = (vx, vy, vz, 0): lane 3 is cleared so that it adds nothing below
          (local.set $v
            (v128.and (local.get $xyz)
              (f32x4.add
                (f32x4.add
                  (f32x4.mul (local.get $c0) (v128.load32_splat offset=0 (local.get $src)))
                  (f32x4.mul (local.get $c1) (v128.load32_splat offset=4 (local.get $src))))
                (f32x4.mul (local.get $c2) (v128.load32_splat offset=8 (local.get $src))))))
          ;; s = (vx*vx + vy*vy) + (vz*vz + 0) in every lane
          (local.set $s (f32x4.mul (local.get $v) (local.get $v)))
          (local.set $s
            (f32x4.add (local.get $s)
              (i8x16.shuffle 4 5 6 7 0 1 2 3 12 13 14 15 8 9 10 11 (local.get $s) (local.get $s))))
          (local.set $s
            (f32x4.add (local.get $s)
              (i8x16.shuffle 8 9 10 11 12 13 14 15 0 1 2 3 4 5 6 7 (local.get $s) (local.get $s))))
          (local.set $s
            (v128.bitselect
              (f32x4.div (local.get $one) (f32x4.sqrt (local.get $s)))
              (local.get $s)
              (f32x4.gt (local.get $s) (local.get $zero))))
          (local.set $v (f32x4.mul (local.get $v) (local.get $s)))
          (v128.store64_lane offset=0 0 (local.get $dst) (local.get $v))
          (v128.store32_lane offset=8 2 (local.get $dst) (local.get $v))
          (local.set $src (i32.add (local.get $src) (local.get $stride)))
          (local.set $dst (i32.add (local.get $dst) (local.get $stride)))
          (br_if $next (local.tee $n (i32.sub (local.get $n) (i32.const 1))))))))

  ;; vec4s, as vec4.transformMat4: ((c0*x + c1*y) + c2*z) + c3*w.
  (func (export "vec4s") (param $src i32) (param $dst i32) (param $n i32) (param $stride i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $c3 v128)
    (local.set $c0 (v128.load offset=0 (i32.const 0)))
    (local.set $c1 (v128.load offset=16 (i32.const 0)))
    (local.set $c2 (v128.load offset=32 (i32.const 0)))
    (local.set $c3 (v128.load offset=48 (i32.const 0)))
    (if (i32.gt_s (local.get $n) (i32.const 0))
      (then
        (loop $next
          (v128.store (local.get $dst)
            (f32x4.add
              (f32x4.add
                (f32x4.add
                  (f32x4.mul (local.get $c0) (v128.load32_splat offset=0 (local.get $src)))
                  (f32x4.mul (local.get $c1) (v128.load32_splat offset=4 (local.get $src))))
                (f32x4.mul (local.get $c2) (v128.load32_splat offset=8 (local.get $src))))
              (f32x4.mul (local.get $c3) (v128.load32_splat offset=12 (local.get $src)))))
          (local.set $src (i32.add (local.get $src) (local.get $stride)))
          (local.set $dst (i32.add (local.get $dst) (local.get $stride)))
          (br_if $next (local.tee $n (i32.sub (local.get $n) (i32.const 1))))))))
