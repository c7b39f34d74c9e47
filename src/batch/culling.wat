;; glmx batch kernels: frustum culling of bounding spheres and boxes, WebAssembly SIMD
;; (f32x4).
;;
;; Module fields only: scripts/build-wasm.mjs joins the .wat files of src/batch/ into one
;; module (see vectors.wat). Byte addresses. $planes holds 32 floats, the six frustum planes
;; laid out by component, four planes per vector: a0..a3, b0..b3, c0..c3, d0..d3 (planes 0-3),
;; then a4 a5 a4 a5, b4 b5 b4 b5, … (planes 4 and 5, twice); for boxes the absolute values |a|, |b|, |c| follow at $planes + 128 (24 floats,
;; the same layout without d). Each object is tested against all six planes at once (two
;; vectors of four), the planes in lanes: visible unless some plane's signed distance is
;; below 0 (NaN distances count as visible, as in the js backend). One byte 1/0 per object
;; at $out; the result is the number visible.

  ;; Spheres [x, y, z, r], 16 bytes each, one at a time (the tail of $cullSpheres): distance =
  ;; ((a x + b y) + c z) + (d + r).
  (func $cullSpheresOne (param $src i32) (param $planes i32) (param $out i32) (param $n i32) (result i32)
    (local $x v128) (local $y v128) (local $z v128) (local $r v128)
    (local $a0 v128) (local $b0 v128) (local $c0 v128) (local $d0 v128)
    (local $a1 v128) (local $b1 v128) (local $c1 v128) (local $d1 v128)
    (local $zero v128) (local $vis i32) (local $count i32)
    (local.set $a0 (v128.load offset=0 (local.get $planes)))
    (local.set $b0 (v128.load offset=16 (local.get $planes)))
    (local.set $c0 (v128.load offset=32 (local.get $planes)))
    (local.set $d0 (v128.load offset=48 (local.get $planes)))
    (local.set $a1 (v128.load offset=64 (local.get $planes)))
    (local.set $b1 (v128.load offset=80 (local.get $planes)))
    (local.set $c1 (v128.load offset=96 (local.get $planes)))
    (local.set $d1 (v128.load offset=112 (local.get $planes)))
    (local.set $zero (v128.const f32x4 0 0 0 0))
    (block $done
      (loop $next
        (br_if $done (i32.le_s (local.get $n) (i32.const 0)))
        (local.set $x (v128.load32_splat offset=0 (local.get $src)))
        (local.set $y (v128.load32_splat offset=4 (local.get $src)))
        (local.set $z (v128.load32_splat offset=8 (local.get $src)))
        (local.set $r (v128.load32_splat offset=12 (local.get $src)))
        (local.set $vis
          (i32.eqz
            (i32x4.bitmask
              (v128.or
                (f32x4.lt
                  (f32x4.add
                    (f32x4.add
                      (f32x4.add (f32x4.mul (local.get $a0) (local.get $x)) (f32x4.mul (local.get $b0) (local.get $y)))
                      (f32x4.mul (local.get $c0) (local.get $z)))
                    (f32x4.add (local.get $d0) (local.get $r)))
                  (local.get $zero))
                (f32x4.lt
                  (f32x4.add
                    (f32x4.add
                      (f32x4.add (f32x4.mul (local.get $a1) (local.get $x)) (f32x4.mul (local.get $b1) (local.get $y)))
                      (f32x4.mul (local.get $c1) (local.get $z)))
                    (f32x4.add (local.get $d1) (local.get $r)))
                  (local.get $zero))))))
        (i32.store8 (local.get $out) (local.get $vis))
        (local.set $count (i32.add (local.get $count) (local.get $vis)))
        (local.set $src (i32.add (local.get $src) (i32.const 16)))
        (local.set $out (i32.add (local.get $out) (i32.const 1)))
        (local.set $n (i32.sub (local.get $n) (i32.const 1)))
        (br $next)))
    (local.get $count))

  ;; Spheres four at a time, SoA (Frostbite's layout): four spheres are loaded and transposed
  ;; into x, y, z and r vectors, then each plane, splatted, tests all four at once, with the
  ;; same operations in the same order as $cullSpheresOne, so the results are the same. $raw
  ;; holds the planes as given (24 floats, before the layout above); the tail goes to
  ;; $cullSpheresOne with the laid-out $planes.
  (func (export "cullSpheres") (param $src i32) (param $raw i32) (param $planes i32) (param $out i32) (param $n i32) (result i32)
    (local $r0 v128) (local $r1 v128) (local $r2 v128) (local $r3 v128)
    (local $t0 v128) (local $t1 v128) (local $t2 v128) (local $t3 v128)
    (local $x v128) (local $y v128) (local $z v128) (local $r v128) (local $culled v128) (local $zero v128)
    (local $a0 v128) (local $b0 v128) (local $c0 v128) (local $d0 v128)
    (local $a1 v128) (local $b1 v128) (local $c1 v128) (local $d1 v128)
    (local $a2 v128) (local $b2 v128) (local $c2 v128) (local $d2 v128)
    (local $a3 v128) (local $b3 v128) (local $c3 v128) (local $d3 v128)
    (local $a4 v128) (local $b4 v128) (local $c4 v128) (local $d4 v128)
    (local $a5 v128) (local $b5 v128) (local $c5 v128) (local $d5 v128)
    (local $count i32)
    (local.set $a0 (v128.load32_splat offset=0 (local.get $raw)))
    (local.set $b0 (v128.load32_splat offset=4 (local.get $raw)))
    (local.set $c0 (v128.load32_splat offset=8 (local.get $raw)))
    (local.set $d0 (v128.load32_splat offset=12 (local.get $raw)))
    (local.set $a1 (v128.load32_splat offset=16 (local.get $raw)))
    (local.set $b1 (v128.load32_splat offset=20 (local.get $raw)))
    (local.set $c1 (v128.load32_splat offset=24 (local.get $raw)))
    (local.set $d1 (v128.load32_splat offset=28 (local.get $raw)))
    (local.set $a2 (v128.load32_splat offset=32 (local.get $raw)))
    (local.set $b2 (v128.load32_splat offset=36 (local.get $raw)))
    (local.set $c2 (v128.load32_splat offset=40 (local.get $raw)))
    (local.set $d2 (v128.load32_splat offset=44 (local.get $raw)))
    (local.set $a3 (v128.load32_splat offset=48 (local.get $raw)))
    (local.set $b3 (v128.load32_splat offset=52 (local.get $raw)))
    (local.set $c3 (v128.load32_splat offset=56 (local.get $raw)))
    (local.set $d3 (v128.load32_splat offset=60 (local.get $raw)))
    (local.set $a4 (v128.load32_splat offset=64 (local.get $raw)))
    (local.set $b4 (v128.load32_splat offset=68 (local.get $raw)))
    (local.set $c4 (v128.load32_splat offset=72 (local.get $raw)))
    (local.set $d4 (v128.load32_splat offset=76 (local.get $raw)))
    (local.set $a5 (v128.load32_splat offset=80 (local.get $raw)))
    (local.set $b5 (v128.load32_splat offset=84 (local.get $raw)))
    (local.set $c5 (v128.load32_splat offset=88 (local.get $raw)))
    (local.set $d5 (v128.load32_splat offset=92 (local.get $raw)))
    (local.set $zero (v128.const f32x4 0 0 0 0))
    (block $done
      (loop $next
        (br_if $done (i32.lt_s (local.get $n) (i32.const 4)))
        (local.set $r0 (v128.load offset=0 (local.get $src)))
        (local.set $r1 (v128.load offset=16 (local.get $src)))
        (local.set $r2 (v128.load offset=32 (local.get $src)))
        (local.set $r3 (v128.load offset=48 (local.get $src)))
        (local.set $t0 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $r0) (local.get $r1)))
        (local.set $t1 (i8x16.shuffle 0 1 2 3 16 17 18 19 4 5 6 7 20 21 22 23 (local.get $r2) (local.get $r3)))
        (local.set $t2 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $r0) (local.get $r1)))
        (local.set $t3 (i8x16.shuffle 8 9 10 11 24 25 26 27 12 13 14 15 28 29 30 31 (local.get $r2) (local.get $r3)))
        (local.set $x (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $t0) (local.get $t1)))
        (local.set $y (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $t0) (local.get $t1)))
        (local.set $z (i8x16.shuffle 0 1 2 3 4 5 6 7 16 17 18 19 20 21 22 23 (local.get $t2) (local.get $t3)))
        (local.set $r (i8x16.shuffle 8 9 10 11 12 13 14 15 24 25 26 27 28 29 30 31 (local.get $t2) (local.get $t3)))
        (local.set $culled
            (v128.or (v128.or (v128.or (v128.or (v128.or (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a0) (local.get $x)) (f32x4.mul (local.get $b0) (local.get $y)))
                    (f32x4.mul (local.get $c0) (local.get $z)))
                  (f32x4.add (local.get $d0) (local.get $r)))
                (local.get $zero))
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a1) (local.get $x)) (f32x4.mul (local.get $b1) (local.get $y)))
                    (f32x4.mul (local.get $c1) (local.get $z)))
                  (f32x4.add (local.get $d1) (local.get $r)))
                (local.get $zero)))
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a2) (local.get $x)) (f32x4.mul (local.get $b2) (local.get $y)))
                    (f32x4.mul (local.get $c2) (local.get $z)))
                  (f32x4.add (local.get $d2) (local.get $r)))
                (local.get $zero)))
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a3) (local.get $x)) (f32x4.mul (local.get $b3) (local.get $y)))
                    (f32x4.mul (local.get $c3) (local.get $z)))
                  (f32x4.add (local.get $d3) (local.get $r)))
                (local.get $zero)))
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a4) (local.get $x)) (f32x4.mul (local.get $b4) (local.get $y)))
                    (f32x4.mul (local.get $c4) (local.get $z)))
                  (f32x4.add (local.get $d4) (local.get $r)))
                (local.get $zero)))
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a5) (local.get $x)) (f32x4.mul (local.get $b5) (local.get $y)))
                    (f32x4.mul (local.get $c5) (local.get $z)))
                  (f32x4.add (local.get $d5) (local.get $r)))
                (local.get $zero))))
        ;; one byte per sphere: 1 where no plane culled it
        (i32.store (local.get $out)
          (i32x4.extract_lane 0
            (i8x16.narrow_i16x8_u
              (i16x8.narrow_i32x4_u (v128.andnot (v128.const i32x4 1 1 1 1) (local.get $culled)) (local.get $zero))
              (local.get $zero))))
        (local.set $count
          (i32.add (local.get $count) (i32.sub (i32.const 4) (i32.popcnt (i32x4.bitmask (local.get $culled))))))
        (local.set $src (i32.add (local.get $src) (i32.const 64)))
        (local.set $out (i32.add (local.get $out) (i32.const 4)))
        (local.set $n (i32.sub (local.get $n) (i32.const 4)))
        (br $next)))
    (i32.add (local.get $count) (call $cullSpheresOne (local.get $src) (local.get $planes) (local.get $out) (local.get $n))))

  ;; Boxes [cx, cy, cz, ex, ey, ez], 24 bytes each, one at a time (the tail of $cullBoxes): the
  ;; positive vertex's distance, ((a cx + b cy) + c cz) + d + ((|a| ex + |b| ey) + |c| ez).
  (func $cullBoxesOne (param $src i32) (param $planes i32) (param $out i32) (param $n i32) (result i32)
    (local $x v128) (local $y v128) (local $z v128) (local $ex v128) (local $ey v128) (local $ez v128)
    (local $a0 v128) (local $b0 v128) (local $c0 v128) (local $d0 v128)
    (local $a1 v128) (local $b1 v128) (local $c1 v128) (local $d1 v128)
    (local $p0 v128) (local $q0 v128) (local $s0 v128) (local $p1 v128) (local $q1 v128) (local $s1 v128)
    (local $zero v128) (local $vis i32) (local $count i32)
    (local.set $a0 (v128.load offset=0 (local.get $planes)))
    (local.set $b0 (v128.load offset=16 (local.get $planes)))
    (local.set $c0 (v128.load offset=32 (local.get $planes)))
    (local.set $d0 (v128.load offset=48 (local.get $planes)))
    (local.set $a1 (v128.load offset=64 (local.get $planes)))
    (local.set $b1 (v128.load offset=80 (local.get $planes)))
    (local.set $c1 (v128.load offset=96 (local.get $planes)))
    (local.set $d1 (v128.load offset=112 (local.get $planes)))
    (local.set $p0 (v128.load offset=128 (local.get $planes)))
    (local.set $q0 (v128.load offset=144 (local.get $planes)))
    (local.set $s0 (v128.load offset=160 (local.get $planes)))
    (local.set $p1 (v128.load offset=176 (local.get $planes)))
    (local.set $q1 (v128.load offset=192 (local.get $planes)))
    (local.set $s1 (v128.load offset=208 (local.get $planes)))
    (local.set $zero (v128.const f32x4 0 0 0 0))
    (block $done
      (loop $next
        (br_if $done (i32.le_s (local.get $n) (i32.const 0)))
        (local.set $x (v128.load32_splat offset=0 (local.get $src)))
        (local.set $y (v128.load32_splat offset=4 (local.get $src)))
        (local.set $z (v128.load32_splat offset=8 (local.get $src)))
        (local.set $ex (v128.load32_splat offset=12 (local.get $src)))
        (local.set $ey (v128.load32_splat offset=16 (local.get $src)))
        (local.set $ez (v128.load32_splat offset=20 (local.get $src)))
        (local.set $vis
          (i32.eqz
            (i32x4.bitmask
              (v128.or
                (f32x4.lt
                  (f32x4.add
                    (f32x4.add
                      (f32x4.add
                        (f32x4.add (f32x4.mul (local.get $a0) (local.get $x)) (f32x4.mul (local.get $b0) (local.get $y)))
                        (f32x4.mul (local.get $c0) (local.get $z)))
                      (local.get $d0))
                    (f32x4.add
                      (f32x4.add (f32x4.mul (local.get $p0) (local.get $ex)) (f32x4.mul (local.get $q0) (local.get $ey)))
                      (f32x4.mul (local.get $s0) (local.get $ez))))
                  (local.get $zero))
                (f32x4.lt
                  (f32x4.add
                    (f32x4.add
                      (f32x4.add
                        (f32x4.add (f32x4.mul (local.get $a1) (local.get $x)) (f32x4.mul (local.get $b1) (local.get $y)))
                        (f32x4.mul (local.get $c1) (local.get $z)))
                      (local.get $d1))
                    (f32x4.add
                      (f32x4.add (f32x4.mul (local.get $p1) (local.get $ex)) (f32x4.mul (local.get $q1) (local.get $ey)))
                      (f32x4.mul (local.get $s1) (local.get $ez))))
                  (local.get $zero))))))
        (i32.store8 (local.get $out) (local.get $vis))
        (local.set $count (i32.add (local.get $count) (local.get $vis)))
        (local.set $src (i32.add (local.get $src) (i32.const 24)))
        (local.set $out (i32.add (local.get $out) (i32.const 1)))
        (local.set $n (i32.sub (local.get $n) (i32.const 1)))
        (br $next)))
    (local.get $count))

  ;; Boxes four at a time, SoA: four boxes (96 bytes, six loads) are transposed into x, y, z, ex,
  ;; ey and ez vectors with 12 two-source shuffles (each two lanes from either source: shufps),
  ;; then each plane, splatted (42 vectors, loaded once; the loop reloads those that do not fit
  ;; in registers; |a|, |b|, |c| are loaded, not computed, which V8 would redo in the loop), tests all
  ;; four, with the same operations in the same order as $cullBoxesOne. $raw holds the planes as
  ;; given, and at $raw + 320 their |a|, |b|, |c| (18 floats); the tail goes to
  ;; $cullBoxesOne with the laid-out $planes. Four result bytes in one i32 store.
  (func (export "cullBoxes") (param $src i32) (param $raw i32) (param $planes i32) (param $out i32) (param $n i32) (result i32)
    (local $r0 v128) (local $r1 v128) (local $r2 v128) (local $r3 v128) (local $r4 v128) (local $r5 v128)
    (local $p v128) (local $q v128)
    (local $x v128) (local $y v128) (local $z v128) (local $ex v128) (local $ey v128) (local $ez v128)
    (local $culled v128) (local $zero v128)
    (local $a0 v128) (local $b0 v128) (local $c0 v128) (local $d0 v128) (local $a0m v128) (local $b0m v128) (local $c0m v128)
    (local $a1 v128) (local $b1 v128) (local $c1 v128) (local $d1 v128) (local $a1m v128) (local $b1m v128) (local $c1m v128)
    (local $a2 v128) (local $b2 v128) (local $c2 v128) (local $d2 v128) (local $a2m v128) (local $b2m v128) (local $c2m v128)
    (local $a3 v128) (local $b3 v128) (local $c3 v128) (local $d3 v128) (local $a3m v128) (local $b3m v128) (local $c3m v128)
    (local $a4 v128) (local $b4 v128) (local $c4 v128) (local $d4 v128) (local $a4m v128) (local $b4m v128) (local $c4m v128)
    (local $a5 v128) (local $b5 v128) (local $c5 v128) (local $d5 v128) (local $a5m v128) (local $b5m v128) (local $c5m v128)
    (local $count i32)
    (local.set $a0 (v128.load32_splat offset=0 (local.get $raw)))
    (local.set $b0 (v128.load32_splat offset=4 (local.get $raw)))
    (local.set $c0 (v128.load32_splat offset=8 (local.get $raw)))
    (local.set $d0 (v128.load32_splat offset=12 (local.get $raw)))
    (local.set $a0m (v128.load32_splat offset=320 (local.get $raw)))
    (local.set $b0m (v128.load32_splat offset=324 (local.get $raw)))
    (local.set $c0m (v128.load32_splat offset=328 (local.get $raw)))
    (local.set $a1 (v128.load32_splat offset=16 (local.get $raw)))
    (local.set $b1 (v128.load32_splat offset=20 (local.get $raw)))
    (local.set $c1 (v128.load32_splat offset=24 (local.get $raw)))
    (local.set $d1 (v128.load32_splat offset=28 (local.get $raw)))
    (local.set $a1m (v128.load32_splat offset=332 (local.get $raw)))
    (local.set $b1m (v128.load32_splat offset=336 (local.get $raw)))
    (local.set $c1m (v128.load32_splat offset=340 (local.get $raw)))
    (local.set $a2 (v128.load32_splat offset=32 (local.get $raw)))
    (local.set $b2 (v128.load32_splat offset=36 (local.get $raw)))
    (local.set $c2 (v128.load32_splat offset=40 (local.get $raw)))
    (local.set $d2 (v128.load32_splat offset=44 (local.get $raw)))
    (local.set $a2m (v128.load32_splat offset=344 (local.get $raw)))
    (local.set $b2m (v128.load32_splat offset=348 (local.get $raw)))
    (local.set $c2m (v128.load32_splat offset=352 (local.get $raw)))
    (local.set $a3 (v128.load32_splat offset=48 (local.get $raw)))
    (local.set $b3 (v128.load32_splat offset=52 (local.get $raw)))
    (local.set $c3 (v128.load32_splat offset=56 (local.get $raw)))
    (local.set $d3 (v128.load32_splat offset=60 (local.get $raw)))
    (local.set $a3m (v128.load32_splat offset=356 (local.get $raw)))
    (local.set $b3m (v128.load32_splat offset=360 (local.get $raw)))
    (local.set $c3m (v128.load32_splat offset=364 (local.get $raw)))
    (local.set $a4 (v128.load32_splat offset=64 (local.get $raw)))
    (local.set $b4 (v128.load32_splat offset=68 (local.get $raw)))
    (local.set $c4 (v128.load32_splat offset=72 (local.get $raw)))
    (local.set $d4 (v128.load32_splat offset=76 (local.get $raw)))
    (local.set $a4m (v128.load32_splat offset=368 (local.get $raw)))
    (local.set $b4m (v128.load32_splat offset=372 (local.get $raw)))
    (local.set $c4m (v128.load32_splat offset=376 (local.get $raw)))
    (local.set $a5 (v128.load32_splat offset=80 (local.get $raw)))
    (local.set $b5 (v128.load32_splat offset=84 (local.get $raw)))
    (local.set $c5 (v128.load32_splat offset=88 (local.get $raw)))
    (local.set $d5 (v128.load32_splat offset=92 (local.get $raw)))
    (local.set $a5m (v128.load32_splat offset=380 (local.get $raw)))
    (local.set $b5m (v128.load32_splat offset=384 (local.get $raw)))
    (local.set $c5m (v128.load32_splat offset=388 (local.get $raw)))
    (local.set $zero (v128.const f32x4 0 0 0 0))
    (block $done
      (loop $next
        (br_if $done (i32.lt_s (local.get $n) (i32.const 4)))
        ;; [x0 y0 z0 ex0] [ey0 ez0 x1 y1] [z1 ex1 ey1 ez1], then the same for boxes 2 and 3
        (local.set $r0 (v128.load offset=0 (local.get $src)))
        (local.set $r1 (v128.load offset=16 (local.get $src)))
        (local.set $r2 (v128.load offset=32 (local.get $src)))
        (local.set $r3 (v128.load offset=48 (local.get $src)))
        (local.set $r4 (v128.load offset=64 (local.get $src)))
        (local.set $r5 (v128.load offset=80 (local.get $src)))
        ;; [x0 y0 x1 y1], [x2 y2 x3 y3]
        (local.set $p (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 (local.get $r0) (local.get $r1)))
        (local.set $q (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 (local.get $r3) (local.get $r4)))
        (local.set $x (i8x16.shuffle 0 1 2 3 8 9 10 11 16 17 18 19 24 25 26 27 (local.get $p) (local.get $q)))
        (local.set $y (i8x16.shuffle 4 5 6 7 12 13 14 15 20 21 22 23 28 29 30 31 (local.get $p) (local.get $q)))
        ;; [z0 ex0 z1 ex1], [z2 ex2 z3 ex3]
        (local.set $p (i8x16.shuffle 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 (local.get $r0) (local.get $r2)))
        (local.set $q (i8x16.shuffle 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 (local.get $r3) (local.get $r5)))
        (local.set $z (i8x16.shuffle 0 1 2 3 8 9 10 11 16 17 18 19 24 25 26 27 (local.get $p) (local.get $q)))
        (local.set $ex (i8x16.shuffle 4 5 6 7 12 13 14 15 20 21 22 23 28 29 30 31 (local.get $p) (local.get $q)))
        ;; [ey0 ez0 ey1 ez1], [ey2 ez2 ey3 ez3]
        (local.set $p (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 (local.get $r1) (local.get $r2)))
        (local.set $q (i8x16.shuffle 0 1 2 3 4 5 6 7 24 25 26 27 28 29 30 31 (local.get $r4) (local.get $r5)))
        (local.set $ey (i8x16.shuffle 0 1 2 3 8 9 10 11 16 17 18 19 24 25 26 27 (local.get $p) (local.get $q)))
        (local.set $ez (i8x16.shuffle 4 5 6 7 12 13 14 15 20 21 22 23 28 29 30 31 (local.get $p) (local.get $q)))
        (local.set $culled
            (v128.or (v128.or (v128.or (v128.or (v128.or
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add
                      (f32x4.add (f32x4.mul (local.get $a0) (local.get $x)) (f32x4.mul (local.get $b0) (local.get $y)))
                      (f32x4.mul (local.get $c0) (local.get $z)))
                    (local.get $d0))
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a0m) (local.get $ex)) (f32x4.mul (local.get $b0m) (local.get $ey)))
                    (f32x4.mul (local.get $c0m) (local.get $ez))))
                (local.get $zero))
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add
                      (f32x4.add (f32x4.mul (local.get $a1) (local.get $x)) (f32x4.mul (local.get $b1) (local.get $y)))
                      (f32x4.mul (local.get $c1) (local.get $z)))
                    (local.get $d1))
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a1m) (local.get $ex)) (f32x4.mul (local.get $b1m) (local.get $ey)))
                    (f32x4.mul (local.get $c1m) (local.get $ez))))
                (local.get $zero)))
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add
                      (f32x4.add (f32x4.mul (local.get $a2) (local.get $x)) (f32x4.mul (local.get $b2) (local.get $y)))
                      (f32x4.mul (local.get $c2) (local.get $z)))
                    (local.get $d2))
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a2m) (local.get $ex)) (f32x4.mul (local.get $b2m) (local.get $ey)))
                    (f32x4.mul (local.get $c2m) (local.get $ez))))
                (local.get $zero)))
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add
                      (f32x4.add (f32x4.mul (local.get $a3) (local.get $x)) (f32x4.mul (local.get $b3) (local.get $y)))
                      (f32x4.mul (local.get $c3) (local.get $z)))
                    (local.get $d3))
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a3m) (local.get $ex)) (f32x4.mul (local.get $b3m) (local.get $ey)))
                    (f32x4.mul (local.get $c3m) (local.get $ez))))
                (local.get $zero)))
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add
                      (f32x4.add (f32x4.mul (local.get $a4) (local.get $x)) (f32x4.mul (local.get $b4) (local.get $y)))
                      (f32x4.mul (local.get $c4) (local.get $z)))
                    (local.get $d4))
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a4m) (local.get $ex)) (f32x4.mul (local.get $b4m) (local.get $ey)))
                    (f32x4.mul (local.get $c4m) (local.get $ez))))
                (local.get $zero)))
              (f32x4.lt
                (f32x4.add
                  (f32x4.add
                    (f32x4.add
                      (f32x4.add (f32x4.mul (local.get $a5) (local.get $x)) (f32x4.mul (local.get $b5) (local.get $y)))
                      (f32x4.mul (local.get $c5) (local.get $z)))
                    (local.get $d5))
                  (f32x4.add
                    (f32x4.add (f32x4.mul (local.get $a5m) (local.get $ex)) (f32x4.mul (local.get $b5m) (local.get $ey)))
                    (f32x4.mul (local.get $c5m) (local.get $ez))))
                (local.get $zero))))
        ;; one byte per box: 1 where no plane culled it
        (i32.store (local.get $out)
          (i32x4.extract_lane 0
            (i8x16.narrow_i16x8_u
              (i16x8.narrow_i32x4_u (v128.andnot (v128.const i32x4 1 1 1 1) (local.get $culled)) (local.get $zero))
              (local.get $zero))))
        (local.set $count
          (i32.add (local.get $count) (i32.sub (i32.const 4) (i32.popcnt (i32x4.bitmask (local.get $culled))))))
        (local.set $src (i32.add (local.get $src) (i32.const 96)))
        (local.set $out (i32.add (local.get $out) (i32.const 4)))
        (local.set $n (i32.sub (local.get $n) (i32.const 4)))
        (br $next)))
    (i32.add (local.get $count) (call $cullBoxesOne (local.get $src) (local.get $planes) (local.get $out) (local.get $n))))
