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

  ;; Spheres [x, y, z, r], 16 bytes each: distance = ((a x + b y) + c z) + d + r.
  (func (export "cullSpheres") (param $src i32) (param $planes i32) (param $out i32) (param $n i32) (result i32)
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

  ;; Boxes [cx, cy, cz, ex, ey, ez], 24 bytes each: the positive vertex's distance,
  ;; ((a cx + b cy) + c cz) + d + ((|a| ex + |b| ey) + |c| ez).
  (func (export "cullBoxes") (param $src i32) (param $planes i32) (param $out i32) (param $n i32) (result i32)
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
