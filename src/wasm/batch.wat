;; glmx batch kernels: WebAssembly SIMD (f32x4) transforms of flat vertex arrays.
;;
;; The source of truth for src/wasm/batch-wasm.generated.ts: edit this file, then run
;; `node scripts/build-wasm.mjs` (test/batch.test.ts fails until the two agree).
;;
;; Memory (bytes): 0..63 hold four f32x4 columns c0 c1 c2 c3, a mat4's 16 floats in
;; column-major order (for normals: the normal matrix's columns, lane 3 ignored).
;; src/batch.ts owns everything from byte 64 on.
;;
;; A kernel takes byte addresses and byte strides. Each vector is read whole before
;; anything of it is written, and only its own 12 (vec3) or 16 (vec4) bytes are
;; written, so dst may equal src (in place) and interleaved attributes stay as they
;; were. The *Packed kernels work in place on tightly packed vec3s (stride 12): they
;; read 4 points, then write the first 3 with 16-byte stores (each spills into the
;; next point, which is overwritten right after) and the 4th with 8 + 4 bytes.
;;
;; Every component is ((c0*x + c1*y) + c2*z) + c3, rounded to float32 after each
;; operation, in the order of gl-matrix's expression (which gl-matrix evaluates in
;; float64 and rounds once on store).
(module
  ;; The memory comes from src/batch.ts: one for copying through, and one per buffer made
  ;; by batch.allocate, each created at its final size (it never grows: growing detaches
  ;; an ArrayBuffer, which in V8 slows typed-array access in the whole process).
  (import "env" "memory" (memory 1))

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

  ;; pointsAffine in place on packed vec3s, 4 at a time.
  (func (export "pointsAffinePacked") (param $p i32) (param $n i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $c3 v128)
    (local $r0 v128) (local $r1 v128) (local $r2 v128) (local $r3 v128)
    (local.set $c0 (v128.load offset=0 (i32.const 0)))
    (local.set $c1 (v128.load offset=16 (i32.const 0)))
    (local.set $c2 (v128.load offset=32 (i32.const 0)))
    (local.set $c3 (v128.load offset=48 (i32.const 0)))
    (block $done
      (loop $next
        (br_if $done (i32.lt_s (local.get $n) (i32.const 4)))
        (local.set $r0
          (f32x4.add
            (f32x4.add
              (f32x4.add
                (f32x4.mul (local.get $c0) (v128.load32_splat offset=0 (local.get $p)))
                (f32x4.mul (local.get $c1) (v128.load32_splat offset=4 (local.get $p))))
              (f32x4.mul (local.get $c2) (v128.load32_splat offset=8 (local.get $p))))
            (local.get $c3)))
        (local.set $r1
          (f32x4.add
            (f32x4.add
              (f32x4.add
                (f32x4.mul (local.get $c0) (v128.load32_splat offset=12 (local.get $p)))
                (f32x4.mul (local.get $c1) (v128.load32_splat offset=16 (local.get $p))))
              (f32x4.mul (local.get $c2) (v128.load32_splat offset=20 (local.get $p))))
            (local.get $c3)))
        (local.set $r2
          (f32x4.add
            (f32x4.add
              (f32x4.add
                (f32x4.mul (local.get $c0) (v128.load32_splat offset=24 (local.get $p)))
                (f32x4.mul (local.get $c1) (v128.load32_splat offset=28 (local.get $p))))
              (f32x4.mul (local.get $c2) (v128.load32_splat offset=32 (local.get $p))))
            (local.get $c3)))
        (local.set $r3
          (f32x4.add
            (f32x4.add
              (f32x4.add
                (f32x4.mul (local.get $c0) (v128.load32_splat offset=36 (local.get $p)))
                (f32x4.mul (local.get $c1) (v128.load32_splat offset=40 (local.get $p))))
              (f32x4.mul (local.get $c2) (v128.load32_splat offset=44 (local.get $p))))
            (local.get $c3)))
        (v128.store offset=0 (local.get $p) (local.get $r0))
        (v128.store offset=12 (local.get $p) (local.get $r1))
        (v128.store offset=24 (local.get $p) (local.get $r2))
        (v128.store64_lane offset=36 0 (local.get $p) (local.get $r3))
        (v128.store32_lane offset=44 2 (local.get $p) (local.get $r3))
        (local.set $p (i32.add (local.get $p) (i32.const 48)))
        (local.set $n (i32.sub (local.get $n) (i32.const 4)))
        (br $next)))
    (call $pointsAffine (local.get $p) (local.get $p) (local.get $n) (i32.const 12)))

  ;; Points by any matrix, as vec3.transformMat4: (X, Y, Z) / w with w = W || 1.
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
          ;; W || 1: |W| > 0 is false exactly for 0, -0 and NaN
          (local.set $r
            (f32x4.div (local.get $r)
              (v128.bitselect (local.get $w) (local.get $one)
                (f32x4.gt (f32x4.abs (local.get $w)) (local.get $zero)))))
          (v128.store64_lane offset=0 0 (local.get $dst) (local.get $r))
          (v128.store32_lane offset=8 2 (local.get $dst) (local.get $r))
          (local.set $src (i32.add (local.get $src) (local.get $stride)))
          (local.set $dst (i32.add (local.get $dst) (local.get $stride)))
          (br_if $next (local.tee $n (i32.sub (local.get $n) (i32.const 1))))))))

  ;; pointsProjective in place on packed vec3s, 4 at a time.
  (func (export "pointsProjectivePacked") (param $p i32) (param $n i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128) (local $c3 v128)
    (local $r0 v128) (local $r1 v128) (local $r2 v128) (local $r3 v128) (local $w v128)
    (local $one v128) (local $zero v128)
    (local.set $c0 (v128.load offset=0 (i32.const 0)))
    (local.set $c1 (v128.load offset=16 (i32.const 0)))
    (local.set $c2 (v128.load offset=32 (i32.const 0)))
    (local.set $c3 (v128.load offset=48 (i32.const 0)))
    (local.set $one (f32x4.splat (f32.const 1)))
    (local.set $zero (f32x4.splat (f32.const 0)))
    (block $done
      (loop $next
        (br_if $done (i32.lt_s (local.get $n) (i32.const 4)))
        (local.set $r0
          (f32x4.add
            (f32x4.add
              (f32x4.add
                (f32x4.mul (local.get $c0) (v128.load32_splat offset=0 (local.get $p)))
                (f32x4.mul (local.get $c1) (v128.load32_splat offset=4 (local.get $p))))
              (f32x4.mul (local.get $c2) (v128.load32_splat offset=8 (local.get $p))))
            (local.get $c3)))
        (local.set $r1
          (f32x4.add
            (f32x4.add
              (f32x4.add
                (f32x4.mul (local.get $c0) (v128.load32_splat offset=12 (local.get $p)))
                (f32x4.mul (local.get $c1) (v128.load32_splat offset=16 (local.get $p))))
              (f32x4.mul (local.get $c2) (v128.load32_splat offset=20 (local.get $p))))
            (local.get $c3)))
        (local.set $r2
          (f32x4.add
            (f32x4.add
              (f32x4.add
                (f32x4.mul (local.get $c0) (v128.load32_splat offset=24 (local.get $p)))
                (f32x4.mul (local.get $c1) (v128.load32_splat offset=28 (local.get $p))))
              (f32x4.mul (local.get $c2) (v128.load32_splat offset=32 (local.get $p))))
            (local.get $c3)))
        (local.set $r3
          (f32x4.add
            (f32x4.add
              (f32x4.add
                (f32x4.mul (local.get $c0) (v128.load32_splat offset=36 (local.get $p)))
                (f32x4.mul (local.get $c1) (v128.load32_splat offset=40 (local.get $p))))
              (f32x4.mul (local.get $c2) (v128.load32_splat offset=44 (local.get $p))))
            (local.get $c3)))
        (local.set $w (i8x16.shuffle 12 13 14 15 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $r0) (local.get $r0)))
        (local.set $r0
          (f32x4.div (local.get $r0)
            (v128.bitselect (local.get $w) (local.get $one) (f32x4.gt (f32x4.abs (local.get $w)) (local.get $zero)))))
        (local.set $w (i8x16.shuffle 12 13 14 15 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $r1) (local.get $r1)))
        (local.set $r1
          (f32x4.div (local.get $r1)
            (v128.bitselect (local.get $w) (local.get $one) (f32x4.gt (f32x4.abs (local.get $w)) (local.get $zero)))))
        (local.set $w (i8x16.shuffle 12 13 14 15 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $r2) (local.get $r2)))
        (local.set $r2
          (f32x4.div (local.get $r2)
            (v128.bitselect (local.get $w) (local.get $one) (f32x4.gt (f32x4.abs (local.get $w)) (local.get $zero)))))
        (local.set $w (i8x16.shuffle 12 13 14 15 12 13 14 15 12 13 14 15 12 13 14 15 (local.get $r3) (local.get $r3)))
        (local.set $r3
          (f32x4.div (local.get $r3)
            (v128.bitselect (local.get $w) (local.get $one) (f32x4.gt (f32x4.abs (local.get $w)) (local.get $zero)))))
        (v128.store offset=0 (local.get $p) (local.get $r0))
        (v128.store offset=12 (local.get $p) (local.get $r1))
        (v128.store offset=24 (local.get $p) (local.get $r2))
        (v128.store64_lane offset=36 0 (local.get $p) (local.get $r3))
        (v128.store32_lane offset=44 2 (local.get $p) (local.get $r3))
        (local.set $p (i32.add (local.get $p) (i32.const 48)))
        (local.set $n (i32.sub (local.get $n) (i32.const 4)))
        (br $next)))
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

  ;; vectors in place on packed vec3s, 4 at a time.
  (func (export "vectorsPacked") (param $p i32) (param $n i32)
    (local $c0 v128) (local $c1 v128) (local $c2 v128)
    (local $r0 v128) (local $r1 v128) (local $r2 v128) (local $r3 v128)
    (local.set $c0 (v128.load offset=0 (i32.const 0)))
    (local.set $c1 (v128.load offset=16 (i32.const 0)))
    (local.set $c2 (v128.load offset=32 (i32.const 0)))
    (block $done
      (loop $next
        (br_if $done (i32.lt_s (local.get $n) (i32.const 4)))
        (local.set $r0
          (f32x4.add
            (f32x4.add
              (f32x4.mul (local.get $c0) (v128.load32_splat offset=0 (local.get $p)))
              (f32x4.mul (local.get $c1) (v128.load32_splat offset=4 (local.get $p))))
            (f32x4.mul (local.get $c2) (v128.load32_splat offset=8 (local.get $p)))))
        (local.set $r1
          (f32x4.add
            (f32x4.add
              (f32x4.mul (local.get $c0) (v128.load32_splat offset=12 (local.get $p)))
              (f32x4.mul (local.get $c1) (v128.load32_splat offset=16 (local.get $p))))
            (f32x4.mul (local.get $c2) (v128.load32_splat offset=20 (local.get $p)))))
        (local.set $r2
          (f32x4.add
            (f32x4.add
              (f32x4.mul (local.get $c0) (v128.load32_splat offset=24 (local.get $p)))
              (f32x4.mul (local.get $c1) (v128.load32_splat offset=28 (local.get $p))))
            (f32x4.mul (local.get $c2) (v128.load32_splat offset=32 (local.get $p)))))
        (local.set $r3
          (f32x4.add
            (f32x4.add
              (f32x4.mul (local.get $c0) (v128.load32_splat offset=36 (local.get $p)))
              (f32x4.mul (local.get $c1) (v128.load32_splat offset=40 (local.get $p))))
            (f32x4.mul (local.get $c2) (v128.load32_splat offset=44 (local.get $p)))))
        (v128.store offset=0 (local.get $p) (local.get $r0))
        (v128.store offset=12 (local.get $p) (local.get $r1))
        (v128.store offset=24 (local.get $p) (local.get $r2))
        (v128.store64_lane offset=36 0 (local.get $p) (local.get $r3))
        (v128.store32_lane offset=44 2 (local.get $p) (local.get $r3))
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
)
