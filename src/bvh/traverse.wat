;; glmx/bvh wasm kernels: rays through a 4-wide tree (src/bvh/layout.ts) over a mesh resident in
;; this memory, four child boxes per f32x4 slab test, the triangles by the float64 watertight
;; test of src/watertight.ts, operation for operation (so each hit's triangle, t, u, v, w are the
;; js path's bits: wasm's f64 arithmetic is IEEE's, without fused operations).
;;
;; Module fields only: scripts/build-bvh-wasm.mjs wraps them in a module whose memory is
;; imported (env.memory), as scripts/build-wasm.mjs does for src/batch/. Byte addresses; the
;; layout of the memory is src/bvh/wasm.ts's:
;;   0   the mesh (i32s): positions (a box tree's boxes), indices, index bytes (0: none, 2, 4),
;;       vertices, triangles, nodes, node count, items, item count, the leaf-order copy of the
;;       triangles (or 0: none; 36 bytes an item: its three vertices), a box tree's flags
;;   64  32 bytes of scratch (one node's four entry distances; a child box being refit)
;;   128 the traversal stack, 512 entries of 8 bytes (child word i32, entry distance f32)
;;   4224 the rays: 256 origins (three f64 each), then at 10368 their 256 directions
;;   16512 the results, 40 bytes each (t, u, v, w: f64; the triangle: i32)
;;   26752 one leaf's sheared triangles, 80 bytes each (nine f64, the triangle's number)
;;
;; The box test (Ize, "Robust BVH ray traversal", JCGT 2(2), 2013, by widening): distances are
;; in units of the direction's major component (t' = t·|d[kz]|, so 1 / d'[kz] = ±1 and every
;; other |1 / d'[a]| ≥ 1, clamped at 2⁶⁴), each box widened by w = 2⁻¹⁸·M on every side, M the
;; largest magnitude of the origin and the root box over the axes. In float32,
;; t = plane · inv + c with c = −fl(origin ± w) · inv rounded once: the roundings (each at most
;; 2⁻²⁴ of a value ≤ 2M) move the plane by at most 2⁻²¹·M, so the float32 interval contains the
;; exact one of the box widened by 2⁻¹⁹·M, and that contains the t of every hit src/watertight.ts
;; reports on a triangle inside the box (its point lies within 2⁻⁴⁹·M of the triangle). So no box
;; holding a hit is ever rejected, and boxes are passed over only beyond the best hit's t (rounded
;; up): every triangle brute force could report is tested, ties included. Rays whose M is outside
;; 2⁻⁶⁰ … 2⁶⁰ (where float32 would under- or overflow) or that are not finite get −2: the caller
;; casts them in JavaScript.

  ;; Dekker's TwoProduct error: a·b − p exactly, p = fl(a·b) (src/watertight.ts, productError).
  (func $productError (param $a f64) (param $b f64) (param $p f64) (result f64)
    (local $c f64) (local $ah f64) (local $al f64) (local $bh f64) (local $bl f64)
    (local.set $c (f64.mul (f64.const 134217729) (local.get $a)))
    (local.set $ah (f64.sub (local.get $c) (f64.sub (local.get $c) (local.get $a))))
    (local.set $al (f64.sub (local.get $a) (local.get $ah)))
    (local.set $c (f64.mul (f64.const 134217729) (local.get $b)))
    (local.set $bh (f64.sub (local.get $c) (f64.sub (local.get $c) (local.get $b))))
    (local.set $bl (f64.sub (local.get $b) (local.get $bh)))
    (f64.sub
      (f64.mul (local.get $al) (local.get $bl))
      (f64.sub
        (f64.sub
          (f64.sub (local.get $p) (f64.mul (local.get $ah) (local.get $bh)))
          (f64.mul (local.get $al) (local.get $bh)))
        (f64.mul (local.get $ah) (local.get $bl)))))

  ;; (a + ea) − (b + eb) rounded once with its exact sign (src/watertight.ts, exactDifference).
  (func $exactDifference (param $a f64) (param $ea f64) (param $b f64) (param $eb f64) (result f64)
    (local $neg i32) (local $s f64) (local $x f64) (local $bv f64) (local $av f64) (local $i f64)
    (local $x0 f64) (local $z0 f64) (local $j f64) (local $x1 f64) (local $x2 f64) (local $x3 f64)
    (local $v f64)
    (if (i32.or
          (f64.lt (local.get $a) (local.get $b))
          (i32.and (f64.eq (local.get $a) (local.get $b)) (f64.lt (local.get $ea) (local.get $eb))))
      (then
        (local.set $s (local.get $a))
        (local.set $a (local.get $b))
        (local.set $b (local.get $s))
        (local.set $s (local.get $ea))
        (local.set $ea (local.get $eb))
        (local.set $eb (local.get $s))
        (local.set $neg (i32.const 1))))
    ;; Two_One_Diff(a, ea, eb) → (j, z0, x0)
    (local.set $x (f64.sub (local.get $ea) (local.get $eb)))
    (local.set $bv (f64.sub (local.get $ea) (local.get $x)))
    (local.set $av (f64.add (local.get $x) (local.get $bv)))
    (local.set $x0 (f64.add (f64.sub (local.get $ea) (local.get $av)) (f64.sub (local.get $bv) (local.get $eb))))
    (local.set $i (local.get $x))
    (local.set $x (f64.add (local.get $a) (local.get $i)))
    (local.set $bv (f64.sub (local.get $x) (local.get $a)))
    (local.set $av (f64.sub (local.get $x) (local.get $bv)))
    (local.set $z0 (f64.add (f64.sub (local.get $a) (local.get $av)) (f64.sub (local.get $i) (local.get $bv))))
    (local.set $j (local.get $x))
    ;; Two_One_Diff(j, z0, b) → (x3, x2, x1)
    (local.set $x (f64.sub (local.get $z0) (local.get $b)))
    (local.set $bv (f64.sub (local.get $z0) (local.get $x)))
    (local.set $av (f64.add (local.get $x) (local.get $bv)))
    (local.set $x1 (f64.add (f64.sub (local.get $z0) (local.get $av)) (f64.sub (local.get $bv) (local.get $b))))
    (local.set $i (local.get $x))
    (local.set $x (f64.add (local.get $j) (local.get $i)))
    (local.set $bv (f64.sub (local.get $x) (local.get $j)))
    (local.set $av (f64.sub (local.get $x) (local.get $bv)))
    (local.set $x2 (f64.add (f64.sub (local.get $j) (local.get $av)) (f64.sub (local.get $i) (local.get $bv))))
    (local.set $x3 (local.get $x))
    (local.set $v
      (f64.add (local.get $x3) (f64.add (local.get $x2) (f64.add (local.get $x1) (local.get $x0)))))
    (if (f64.eq (local.get $v) (f64.const 0))
      (then
        ;; the leading nonzero component's sign, at the smallest magnitude
        (local.set $s
          (select (local.get $x3)
            (select (local.get $x2)
              (select (local.get $x1) (local.get $x0) (f64.ne (local.get $x1) (f64.const 0)))
              (f64.ne (local.get $x2) (f64.const 0)))
            (f64.ne (local.get $x3) (f64.const 0))))
        (local.set $v
          (select (f64.const 0x1p-1074)
            (select (f64.const -0x1p-1074) (f64.const 0) (f64.lt (local.get $s) (f64.const 0)))
            (f64.gt (local.get $s) (f64.const 0))))))
    (select (f64.neg (local.get $v)) (local.get $v) (local.get $neg)))

  ;; The edge function px·qy − py·qx where float64 does not show its sign (src/watertight.ts,
  ;; exactEdge); the float64 test beyond Shewchuk's ccwerrboundA, (3 + 16ε)ε =
  ;; 0x1.8000000000004p-52, is inline in $cast.
  (func $exactEdge (param $px f64) (param $py f64) (param $qx f64) (param $qy f64) (result f64)
    (local $a f64) (local $b f64)
    (local.set $a (f64.mul (local.get $px) (local.get $qy)))
    (local.set $b (f64.mul (local.get $py) (local.get $qx)))
    (call $exactDifference
      (local.get $a) (call $productError (local.get $px) (local.get $qy) (local.get $a))
      (local.get $b) (call $productError (local.get $py) (local.get $qx) (local.get $b))))

  ;; The tie-break for zero edge functions (src/watertight.ts, ownsZeroEdges): 1 where the
  ;; triangle owns every zero edge.
  (func $ownsZeroEdges (param $sign f64) (param $u f64) (param $v f64) (param $w f64)
    (param $ax f64) (param $ay f64) (param $bx f64) (param $by f64) (param $cx f64) (param $cy f64)
    (result i32)
    (local $e f64)
    (if (f64.eq (local.get $u) (f64.const 0))
      (then
        (local.set $e (f64.sub (local.get $cy) (local.get $by)))
        (if (f64.eq (local.get $e) (f64.const 0)) (then (local.set $e (f64.sub (local.get $bx) (local.get $cx)))))
        (if (i32.eqz (f64.gt (f64.mul (local.get $sign) (local.get $e)) (f64.const 0))) (then (return (i32.const 0))))))
    (if (f64.eq (local.get $v) (f64.const 0))
      (then
        (local.set $e (f64.sub (local.get $ay) (local.get $cy)))
        (if (f64.eq (local.get $e) (f64.const 0)) (then (local.set $e (f64.sub (local.get $cx) (local.get $ax)))))
        (if (i32.eqz (f64.gt (f64.mul (local.get $sign) (local.get $e)) (f64.const 0))) (then (return (i32.const 0))))))
    (if (f64.eq (local.get $w) (f64.const 0))
      (then
        (local.set $e (f64.sub (local.get $by) (local.get $ay)))
        (if (f64.eq (local.get $e) (f64.const 0)) (then (local.set $e (f64.sub (local.get $ax) (local.get $bx)))))
        (if (i32.eqz (f64.gt (f64.mul (local.get $sign) (local.get $e)) (f64.const 0))) (then (return (i32.const 0))))))
    (i32.const 1))

  ;; One axis of the box test: from the origin's coordinate o, the direction's d, |d[kz]| and the
  ;; widening w, the float32 inverse (clamped at 2⁶⁴), the constants of the near and far planes
  ;; (−fl(o ± w) · inv, rounded once) and whether the near plane is the min (1) or the max (0).
  (func $axis (param $o f64) (param $d f64) (param $dmaj f64) (param $w f64) (result f32 f32 f32 i32)
    (local $inv f64) (local $invf f32) (local $up i32) (local $s f64)
    (local.set $inv (f64.div (local.get $dmaj) (local.get $d)))
    (if (i32.eqz (f64.le (f64.abs (local.get $inv)) (f64.const 0x1p64)))
      (then (local.set $inv (f64.copysign (f64.const 0x1p64) (local.get $inv)))))
    (local.set $invf (f32.demote_f64 (local.get $inv)))
    (local.set $up (f32.ge (local.get $invf) (f32.const 0)))
    (local.set $s (select (local.get $w) (f64.neg (local.get $w)) (local.get $up)))
    (local.get $invf)
    (f32.demote_f64
      (f64.neg (f64.mul (f64.promote_f32 (f32.demote_f64 (f64.add (local.get $o) (local.get $s))))
                        (f64.promote_f32 (local.get $invf)))))
    (f32.demote_f64
      (f64.neg (f64.mul (f64.promote_f32 (f32.demote_f64 (f64.sub (local.get $o) (local.get $s))))
                        (f64.promote_f32 (local.get $invf)))))
    (local.get $up))

  ;; The largest magnitude of the root box on the axis at byte $a of node 0 (min lanes at $a, max
  ;; lanes at $a + 48), or −1 where every slot is empty.
  (func $rootExtent (param $a i32) (result f64)
    (local $lo f32) (local $hi f32) (local $k i32) (local $x f32)
    (local.set $lo (f32.const inf))
    (local.set $hi (f32.const -inf))
    (loop $slot
      (local.set $x (f32.load (i32.add (local.get $a) (local.get $k))))
      (if (f32.lt (local.get $x) (local.get $lo)) (then (local.set $lo (local.get $x))))
      (local.set $x (f32.load offset=48 (i32.add (local.get $a) (local.get $k))))
      (if (f32.gt (local.get $x) (local.get $hi)) (then (local.set $hi (local.get $x))))
      (local.set $k (i32.add (local.get $k) (i32.const 4)))
      (br_if $slot (i32.lt_u (local.get $k) (i32.const 16))))
    (if (result f64) (f32.le (local.get $lo) (local.get $hi))
      (then (f64.promote_f32 (f32.max (f32.abs (local.get $lo)) (f32.abs (local.get $hi)))))
      (else (f64.const -1))))

  ;; One ray (its origin at $r, its direction at $r + 6144) through the tree: its nearest hit with t ≤ $tMax (or with $any, the
  ;; first hit found) written at $out (t, u, v, w, then the triangle); returns the triangle, −1
  ;; for no hit, −2 for a ray the caller must cast in JavaScript (see the header).
  (func $cast (param $r i32) (param $out i32) (param $tMax f64) (param $any i32) (result i32)
    (local $positions i32) (local $indices i32) (local $indexBytes i32) (local $nv i32) (local $nt i32)
    (local $nodes i32) (local $nodeCount i32) (local $items i32) (local $itemCount i32)
    (local $adx f64) (local $ady f64) (local $adz f64) (local $kx i32) (local $ky i32) (local $kz i32)
    (local $dkz f64) (local $dmaj f64) (local $sx f64) (local $sy f64) (local $sz f64)
    (local $ox f64) (local $oy f64) (local $oz f64) (local $m f64) (local $e f64) (local $a i32)
    (local $wide f64)
    (local $invX v128) (local $invY v128) (local $invZ v128)
    (local $nearX v128) (local $nearY v128) (local $nearZ v128)
    (local $farX v128) (local $farY v128) (local $farZ v128)
    (local $f0 f32) (local $f1 f32) (local $f2 f32) (local $up i32)
    (local $nxo i32) (local $fxo i32) (local $nyo i32) (local $fyo i32) (local $nzo i32) (local $fzo i32)
    (local $thr f32) (local $thr4 v128) (local $near v128) (local $far v128) (local $node i32)
    (local $mask i32) (local $sp i32) (local $base i32) (local $word i32) (local $visits i32)
    (local $lane i32) (local $child i32) (local $nr f32) (local $j i32)
    (local $k i32) (local $end i32) (local $tri i32) (local $ia i32) (local $ib i32) (local $ic i32)
    (local $pa i32) (local $pb i32) (local $pc i32)
    (local $ax f64) (local $ay f64) (local $az f64) (local $bx f64) (local $by f64) (local $bz f64)
    (local $cx f64) (local $cy f64) (local $cz f64)
    (local $u f64) (local $v f64) (local $w f64) (local $det f64) (local $ts f64) (local $t f64)
    (local $bestT f64) (local $bestU f64) (local $bestV f64) (local $bestW f64) (local $bestTri i32)
    (local $ea f64) (local $eb f64) (local $n i32) (local $leafTris i32)
    (local.set $positions (i32.load offset=0 (i32.const 0)))
    (local.set $indices (i32.load offset=4 (i32.const 0)))
    (local.set $indexBytes (i32.load offset=8 (i32.const 0)))
    (local.set $nv (i32.load offset=12 (i32.const 0)))
    (local.set $nt (i32.load offset=16 (i32.const 0)))
    (local.set $nodes (i32.load offset=20 (i32.const 0)))
    (local.set $nodeCount (i32.load offset=24 (i32.const 0)))
    (local.set $items (i32.load offset=28 (i32.const 0)))
    (local.set $itemCount (i32.load offset=32 (i32.const 0)))
    (local.set $leafTris (i32.load offset=36 (i32.const 0)))
    (local.set $bestT (f64.const inf))
    (local.set $bestTri (i32.const -1))
    (i32.store offset=32 (local.get $out) (i32.const -1))
    ;; the shear (src/watertight.ts, shearRay): kz the first largest |d|, kx and ky the next two
    (local.set $adx (f64.abs (f64.load offset=6144 (local.get $r))))
    (local.set $ady (f64.abs (f64.load offset=6152 (local.get $r))))
    (local.set $adz (f64.abs (f64.load offset=6160 (local.get $r))))
    (local.set $kz (i32.const 2))
    (if (i32.and (f64.ge (local.get $adx) (local.get $ady)) (f64.ge (local.get $adx) (local.get $adz)))
      (then (local.set $kz (i32.const 0)))
      (else (if (f64.ge (local.get $ady) (local.get $adz)) (then (local.set $kz (i32.const 1))))))
    (local.set $kx (select (i32.const 0) (i32.add (local.get $kz) (i32.const 1)) (i32.eq (local.get $kz) (i32.const 2))))
    (local.set $ky (select (i32.const 0) (i32.add (local.get $kx) (i32.const 1)) (i32.eq (local.get $kx) (i32.const 2))))
    (local.set $dkz (f64.load offset=6144 (i32.add (local.get $r) (i32.shl (local.get $kz) (i32.const 3)))))
    (if (i32.or (f64.eq (local.get $dkz) (f64.const 0)) (f64.ne (local.get $dkz) (local.get $dkz)))
      (then (return (i32.const -1))))
    (if (f64.lt (local.get $dkz) (f64.const 0))
      (then
        (local.set $a (local.get $kx))
        (local.set $kx (local.get $ky))
        (local.set $ky (local.get $a))))
    (local.set $sx (f64.div (f64.load offset=6144 (i32.add (local.get $r) (i32.shl (local.get $kx) (i32.const 3)))) (local.get $dkz)))
    (local.set $sy (f64.div (f64.load offset=6144 (i32.add (local.get $r) (i32.shl (local.get $ky) (i32.const 3)))) (local.get $dkz)))
    (local.set $sz (f64.div (f64.const 1) (local.get $dkz)))
    (local.set $ox (f64.load (i32.add (local.get $r) (i32.shl (local.get $kx) (i32.const 3)))))
    (local.set $oy (f64.load (i32.add (local.get $r) (i32.shl (local.get $ky) (i32.const 3)))))
    (local.set $oz (f64.load (i32.add (local.get $r) (i32.shl (local.get $kz) (i32.const 3)))))
    ;; a ray that is not finite goes to JavaScript (brute force there)
    (local.set $a (i32.const 0))
    (loop $finite
      (local.set $e (f64.load (i32.add (local.get $r) (local.get $a))))
      (local.set $e (f64.add (local.get $e) (f64.load offset=6144 (i32.add (local.get $r) (local.get $a)))))
      ;; e − e is 0 exactly where the sum of the origin's and the direction's coordinate is finite
      (if (f64.ne (f64.sub (local.get $e) (local.get $e)) (f64.const 0))
        (then (i32.store offset=32 (local.get $out) (i32.const -2)) (return (i32.const -2))))
      (local.set $a (i32.add (local.get $a) (i32.const 8)))
      (br_if $finite (i32.lt_u (local.get $a) (i32.const 24))))
    ;; no hit can have t < 0 (nor t > a negative or NaN tMax)
    (if (i32.eqz (f64.ge (local.get $tMax) (f64.const 0))) (then (return (i32.const -1))))
    ;; the scale M: the largest |origin| + |root box| over the axes
    (local.set $a (i32.const 0))
    (loop $scale
      (local.set $e (f64.abs (f64.load (i32.add (local.get $r) (i32.shl (local.get $a) (i32.const 3))))))
      (local.set $e (f64.add (local.get $e)
        (f64.max (f64.const 0) (call $rootExtent (i32.add (local.get $nodes) (i32.shl (local.get $a) (i32.const 4)))))))
      (if (i32.eqz (f64.le (local.get $e) (local.get $m))) (then (local.set $m (local.get $e))))
      (local.set $a (i32.add (local.get $a) (i32.const 1)))
      (br_if $scale (i32.lt_u (local.get $a) (i32.const 3))))
    (if (i32.eqz (i32.and (f64.ge (local.get $m) (f64.const 0x1p-60)) (f64.le (local.get $m) (f64.const 0x1p60))))
      (then (i32.store offset=32 (local.get $out) (i32.const -2)) (return (i32.const -2))))
    (local.set $dmaj (f64.abs (local.get $dkz)))
    (local.set $wide (f64.mul (f64.const 0x1p-18) (local.get $m)))
    ;; the slab constants: near planes use the origin moved by +w along the ray's direction on
    ;; that axis, far planes by −w, so that the widened box's interval is computed
    (call $axis (f64.load offset=0 (local.get $r)) (f64.load offset=6144 (local.get $r)) (local.get $dmaj) (local.get $wide))
    (local.set $up) (local.set $f2) (local.set $f1) (local.set $f0)
    (local.set $invX (f32x4.splat (local.get $f0)))
    (local.set $nearX (f32x4.splat (local.get $f1)))
    (local.set $farX (f32x4.splat (local.get $f2)))
    (local.set $nxo (select (i32.const 0) (i32.const 48) (local.get $up)))
    (local.set $fxo (select (i32.const 48) (i32.const 0) (local.get $up)))
    (call $axis (f64.load offset=8 (local.get $r)) (f64.load offset=6152 (local.get $r)) (local.get $dmaj) (local.get $wide))
    (local.set $up) (local.set $f2) (local.set $f1) (local.set $f0)
    (local.set $invY (f32x4.splat (local.get $f0)))
    (local.set $nearY (f32x4.splat (local.get $f1)))
    (local.set $farY (f32x4.splat (local.get $f2)))
    (local.set $nyo (select (i32.const 16) (i32.const 64) (local.get $up)))
    (local.set $fyo (select (i32.const 64) (i32.const 16) (local.get $up)))
    (call $axis (f64.load offset=16 (local.get $r)) (f64.load offset=6160 (local.get $r)) (local.get $dmaj) (local.get $wide))
    (local.set $up) (local.set $f2) (local.set $f1) (local.set $f0)
    (local.set $invZ (f32x4.splat (local.get $f0)))
    (local.set $nearZ (f32x4.splat (local.get $f1)))
    (local.set $farZ (f32x4.splat (local.get $f2)))
    (local.set $nzo (select (i32.const 32) (i32.const 80) (local.get $up)))
    (local.set $fzo (select (i32.const 80) (i32.const 32) (local.get $up)))
    ;; byte offsets of the sheared axes within a vertex
    (local.set $kx (i32.shl (local.get $kx) (i32.const 2)))
    (local.set $ky (i32.shl (local.get $ky) (i32.const 2)))
    (local.set $kz (i32.shl (local.get $kz) (i32.const 2)))
    ;; boxes entered beyond this distance (tMax's, then the best hit's, rounded up) are passed over
    (local.set $thr (f32.demote_f64 (f64.mul (f64.mul (local.get $tMax) (local.get $dmaj)) (f64.const 0x1.00001p0))))
    (local.set $thr4 (f32x4.splat (local.get $thr)))
    (block $done
      (loop $next
        (block $pop
          (if (i32.lt_s (local.get $word) (i32.const 0))
            (then
              ;; a leaf: items[first … first + count), clamped to the items
              (local.set $k (i32.and (local.get $word) (i32.const 0x7ffffff)))
              (local.set $end (i32.add (local.get $k) (i32.and (i32.shr_u (local.get $word) (i32.const 27)) (i32.const 15))))
              (if (i32.gt_u (local.get $end) (local.get $itemCount)) (then (local.set $end (local.get $itemCount))))
              (local.set $n (i32.const 0))
              (block $gathered
                (loop $gather
                  (br_if $gathered (i32.ge_u (local.get $k) (local.get $end)))
                  (local.set $tri (i32.load (i32.add (local.get $items) (i32.shl (local.get $k) (i32.const 2)))))
                  (local.set $k (i32.add (local.get $k) (i32.const 1)))
                  (br_if $gather (i32.ge_u (local.get $tri) (local.get $nt)))
                  (if (local.get $leafTris)
                    (then
                      ;; the triangle's vertices copied in leaf order (placeMesh's leafTriangles)
                      (local.set $pa (i32.add (local.get $leafTris) (i32.mul (i32.sub (local.get $k) (i32.const 1)) (i32.const 36))))
                      (local.set $pb (i32.add (local.get $pa) (i32.const 12)))
                      (local.set $pc (i32.add (local.get $pa) (i32.const 24))))
                    (else
                      (if (i32.eq (local.get $indexBytes) (i32.const 4))
                        (then
                          (local.set $a (i32.add (local.get $indices) (i32.mul (local.get $tri) (i32.const 12))))
                          (local.set $ia (i32.load offset=0 (local.get $a)))
                          (local.set $ib (i32.load offset=4 (local.get $a)))
                          (local.set $ic (i32.load offset=8 (local.get $a))))
                        (else
                          (if (i32.eq (local.get $indexBytes) (i32.const 2))
                            (then
                              (local.set $a (i32.add (local.get $indices) (i32.mul (local.get $tri) (i32.const 6))))
                              (local.set $ia (i32.load16_u offset=0 (local.get $a)))
                              (local.set $ib (i32.load16_u offset=2 (local.get $a)))
                              (local.set $ic (i32.load16_u offset=4 (local.get $a))))
                            (else
                              (local.set $ia (i32.mul (local.get $tri) (i32.const 3)))
                              (local.set $ib (i32.add (local.get $ia) (i32.const 1)))
                              (local.set $ic (i32.add (local.get $ia) (i32.const 2)))))))
                      (br_if $gather
                        (i32.or (i32.or (i32.ge_u (local.get $ia) (local.get $nv)) (i32.ge_u (local.get $ib) (local.get $nv)))
                          (i32.ge_u (local.get $ic) (local.get $nv))))
                      (local.set $pa (i32.add (local.get $positions) (i32.mul (local.get $ia) (i32.const 12))))
                      (local.set $pb (i32.add (local.get $positions) (i32.mul (local.get $ib) (i32.const 12))))
                      (local.set $pc (i32.add (local.get $positions) (i32.mul (local.get $ic) (i32.const 12))))))
                  ;; the vertices sheared as src/bvh/ray.ts's leaf loop does, kept at 26752 + 80 n
                  (local.set $az (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $pa) (local.get $kz)))) (local.get $oz)))
                  (local.set $bz (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $pb) (local.get $kz)))) (local.get $oz)))
                  (local.set $cz (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $pc) (local.get $kz)))) (local.get $oz)))
                  (local.set $ax (f64.sub (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $pa) (local.get $kx)))) (local.get $ox))
                    (f64.mul (local.get $sx) (local.get $az))))
                  (local.set $ay (f64.sub (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $pa) (local.get $ky)))) (local.get $oy))
                    (f64.mul (local.get $sy) (local.get $az))))
                  (local.set $bx (f64.sub (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $pb) (local.get $kx)))) (local.get $ox))
                    (f64.mul (local.get $sx) (local.get $bz))))
                  (local.set $by (f64.sub (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $pb) (local.get $ky)))) (local.get $oy))
                    (f64.mul (local.get $sy) (local.get $bz))))
                  (local.set $cx (f64.sub (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $pc) (local.get $kx)))) (local.get $ox))
                    (f64.mul (local.get $sx) (local.get $cz))))
                  (local.set $cy (f64.sub (f64.sub (f64.promote_f32 (f32.load (i32.add (local.get $pc) (local.get $ky)))) (local.get $oy))
                    (f64.mul (local.get $sy) (local.get $cz))))
                  (local.set $a (i32.mul (local.get $n) (i32.const 80)))
                  (f64.store offset=26752 (local.get $a) (local.get $ax))
                  (f64.store offset=26760 (local.get $a) (local.get $ay))
                  (f64.store offset=26768 (local.get $a) (local.get $az))
                  (f64.store offset=26776 (local.get $a) (local.get $bx))
                  (f64.store offset=26784 (local.get $a) (local.get $by))
                  (f64.store offset=26792 (local.get $a) (local.get $bz))
                  (f64.store offset=26800 (local.get $a) (local.get $cx))
                  (f64.store offset=26808 (local.get $a) (local.get $cy))
                  (f64.store offset=26816 (local.get $a) (local.get $cz))
                  (i32.store offset=26824 (local.get $a) (local.get $tri))
                  (local.set $n (i32.add (local.get $n) (i32.const 1)))
                  (br $gather)))
              ;; then the tests, on values in cache (the loads above overlap: no branch between them is hard to predict)
              (local.set $j (i32.const 0))
              (block $leafDone
                (loop $item
                  (br_if $leafDone (i32.ge_u (local.get $j) (local.get $n)))
                  (local.set $a (i32.mul (local.get $j) (i32.const 80)))
                  (local.set $j (i32.add (local.get $j) (i32.const 1)))
                  (local.set $ax (f64.load offset=26752 (local.get $a)))
                  (local.set $ay (f64.load offset=26760 (local.get $a)))
                  (local.set $az (f64.load offset=26768 (local.get $a)))
                  (local.set $bx (f64.load offset=26776 (local.get $a)))
                  (local.set $by (f64.load offset=26784 (local.get $a)))
                  (local.set $bz (f64.load offset=26792 (local.get $a)))
                  (local.set $cx (f64.load offset=26800 (local.get $a)))
                  (local.set $cy (f64.load offset=26808 (local.get $a)))
                  (local.set $cz (f64.load offset=26816 (local.get $a)))
                  (local.set $tri (i32.load offset=26824 (local.get $a)))
                  ;; src/watertight.ts, shearedHit
                  ;; each edge function inline where float64 shows its sign (src/watertight.ts, edge)
                  (local.set $ea (f64.mul (local.get $cx) (local.get $by)))
                  (local.set $eb (f64.mul (local.get $cy) (local.get $bx)))
                  (local.set $u (f64.sub (local.get $ea) (local.get $eb)))
                  (if (i32.eqz (f64.gt (f64.abs (local.get $u))
                        (f64.mul (f64.const 0x1.8000000000004p-52) (f64.abs (f64.add (local.get $ea) (local.get $eb))))))
                    (then (local.set $u (call $exactEdge (local.get $cx) (local.get $cy) (local.get $bx) (local.get $by)))))
                  (local.set $ea (f64.mul (local.get $ax) (local.get $cy)))
                  (local.set $eb (f64.mul (local.get $ay) (local.get $cx)))
                  (local.set $v (f64.sub (local.get $ea) (local.get $eb)))
                  (if (i32.eqz (f64.gt (f64.abs (local.get $v))
                        (f64.mul (f64.const 0x1.8000000000004p-52) (f64.abs (f64.add (local.get $ea) (local.get $eb))))))
                    (then (local.set $v (call $exactEdge (local.get $ax) (local.get $ay) (local.get $cx) (local.get $cy)))))
                  (local.set $ea (f64.mul (local.get $bx) (local.get $ay)))
                  (local.set $eb (f64.mul (local.get $by) (local.get $ax)))
                  (local.set $w (f64.sub (local.get $ea) (local.get $eb)))
                  (if (i32.eqz (f64.gt (f64.abs (local.get $w))
                        (f64.mul (f64.const 0x1.8000000000004p-52) (f64.abs (f64.add (local.get $ea) (local.get $eb))))))
                    (then (local.set $w (call $exactEdge (local.get $bx) (local.get $by) (local.get $ax) (local.get $ay)))))
                  (br_if $item
                    (i32.and
                      (i32.or (i32.or (f64.lt (local.get $u) (f64.const 0)) (f64.lt (local.get $v) (f64.const 0)))
                        (f64.lt (local.get $w) (f64.const 0)))
                      (i32.or (i32.or (f64.gt (local.get $u) (f64.const 0)) (f64.gt (local.get $v) (f64.const 0)))
                        (f64.gt (local.get $w) (f64.const 0)))))
                  (local.set $det (f64.add (f64.add (local.get $u) (local.get $v)) (local.get $w)))
                  (br_if $item (i32.or (f64.eq (local.get $det) (f64.const 0)) (f64.ne (local.get $det) (local.get $det))))
                  (if (i32.or (i32.or (f64.eq (local.get $u) (f64.const 0)) (f64.eq (local.get $v) (f64.const 0)))
                        (f64.eq (local.get $w) (f64.const 0)))
                    (then
                      (br_if $item
                        (i32.eqz
                          (call $ownsZeroEdges
                            (select (f64.const 1) (f64.const -1) (f64.gt (local.get $det) (f64.const 0)))
                            (local.get $u) (local.get $v) (local.get $w)
                            (local.get $ax) (local.get $ay) (local.get $bx) (local.get $by) (local.get $cx) (local.get $cy))))))
                  (local.set $ts
                    (f64.mul (local.get $sz)
                      (f64.add
                        (f64.add (f64.mul (local.get $u) (local.get $az)) (f64.mul (local.get $v) (local.get $bz)))
                        (f64.mul (local.get $w) (local.get $cz)))))
                  (br_if $item
                    (if (result i32) (f64.gt (local.get $det) (f64.const 0))
                      (then (i32.eqz (f64.ge (local.get $ts) (f64.const 0))))
                      (else (i32.eqz (f64.le (local.get $ts) (f64.const 0))))))
                  (local.set $t (f64.div (local.get $ts) (local.get $det)))
                  (br_if $item (i32.eqz (f64.lt (local.get $t) (f64.const inf))))
                  ;; src/bvh/ray.ts, leafNearest: within [0, tMax], nearer, or as near and a lower number
                  (br_if $item
                    (i32.eqz (i32.and (f64.ge (local.get $t) (f64.const 0)) (f64.le (local.get $t) (local.get $tMax)))))
                  (br_if $item
                    (i32.eqz
                      (i32.or (f64.lt (local.get $t) (local.get $bestT))
                        (i32.and (f64.eq (local.get $t) (local.get $bestT)) (i32.lt_s (local.get $tri) (local.get $bestTri))))))
                  (local.set $bestT (local.get $t))
                  (local.set $bestU (f64.div (local.get $u) (local.get $det)))
                  (local.set $bestV (f64.div (local.get $v) (local.get $det)))
                  (local.set $bestW (f64.div (local.get $w) (local.get $det)))
                  (local.set $bestTri (local.get $tri))
                  (br_if $done (local.get $any))
                  (local.set $thr (f32.demote_f64 (f64.mul (f64.mul (local.get $t) (local.get $dmaj)) (f64.const 0x1.00001p0))))
                  (local.set $thr4 (f32x4.splat (local.get $thr)))
                  (br $item)))
              (br $pop)))
          ;; an inner node: its four boxes at once
          (local.set $visits (i32.add (local.get $visits) (i32.const 1)))
          ;; a tree whose links do not lead down (not one src/bvh/build.ts built) ends the query
          (br_if $done (i32.gt_u (local.get $visits) (local.get $nodeCount)))
          (local.set $node (i32.add (local.get $nodes) (i32.mul (local.get $word) (i32.const 112))))
          (local.set $near
            (f32x4.pmax
              (f32x4.pmax
                (f32x4.add (f32x4.mul (v128.load (i32.add (local.get $node) (local.get $nxo))) (local.get $invX)) (local.get $nearX))
                (f32x4.add (f32x4.mul (v128.load (i32.add (local.get $node) (local.get $nyo))) (local.get $invY)) (local.get $nearY)))
              (f32x4.pmax
                (f32x4.add (f32x4.mul (v128.load (i32.add (local.get $node) (local.get $nzo))) (local.get $invZ)) (local.get $nearZ))
                (v128.const i32x4 0 0 0 0))))
          (local.set $far
            (f32x4.pmin
              (f32x4.pmin
                (f32x4.add (f32x4.mul (v128.load (i32.add (local.get $node) (local.get $fxo))) (local.get $invX)) (local.get $farX))
                (f32x4.add (f32x4.mul (v128.load (i32.add (local.get $node) (local.get $fyo))) (local.get $invY)) (local.get $farY)))
              (f32x4.pmin
                (f32x4.add (f32x4.mul (v128.load (i32.add (local.get $node) (local.get $fzo))) (local.get $invZ)) (local.get $farZ))
                (local.get $thr4))))
          (local.set $mask (i32x4.bitmask (f32x4.le (local.get $near) (local.get $far))))
          (br_if $pop (i32.eqz (local.get $mask)))
          ;; one box entered: visited next, not stacked
          (if (i32.eq (i32.popcnt (local.get $mask)) (i32.const 1))
            (then
              (local.set $child (i32.load offset=96 (i32.add (local.get $node) (i32.shl (i32.ctz (local.get $mask)) (i32.const 2)))))
              (br_if $pop
                (i32.eqz
                  (i32.or (i32.lt_s (local.get $child) (i32.const 0))
                    (i32.and (i32.gt_s (local.get $child) (local.get $word)) (i32.lt_s (local.get $child) (local.get $nodeCount))))))
              (local.set $word (local.get $child))
              (br $next)))
          ;; a stack that would overflow (deeper than any tree src/bvh/build.ts builds) ends the query
          (br_if $done (i32.gt_u (local.get $sp) (i32.const 508)))
          (v128.store (i32.const 64) (local.get $near))
          (local.set $base (local.get $sp))
          (loop $lanes
            (local.set $lane (i32.shl (i32.ctz (local.get $mask)) (i32.const 2)))
            (local.set $mask (i32.and (local.get $mask) (i32.sub (local.get $mask) (i32.const 1))))
            (local.set $child (i32.load offset=96 (i32.add (local.get $node) (local.get $lane))))
            (local.set $nr (f32.load offset=64 (local.get $lane)))
            ;; a leaf, or a node below this one; another link is dropped
            (if (i32.or (i32.lt_s (local.get $child) (i32.const 0))
                  (i32.and (i32.gt_s (local.get $child) (local.get $word)) (i32.lt_s (local.get $child) (local.get $nodeCount))))
              (then
                ;; sorted by entry distance, the nearest on top (any-hit rays keep the node's order)
                (local.set $j (local.get $sp))
                (if (i32.eqz (local.get $any))
                  (then
                    (block $placed
                      (loop $shift
                        (br_if $placed (i32.le_u (local.get $j) (local.get $base)))
                        (br_if $placed
                          (i32.eqz (f32.lt (f32.load offset=124 (i32.shl (local.get $j) (i32.const 3))) (local.get $nr))))
                        (i64.store offset=128 (i32.shl (local.get $j) (i32.const 3))
                          (i64.load offset=120 (i32.shl (local.get $j) (i32.const 3))))
                        (local.set $j (i32.sub (local.get $j) (i32.const 1)))
                        (br $shift)))))
                (i32.store offset=128 (i32.shl (local.get $j) (i32.const 3)) (local.get $child))
                (f32.store offset=132 (i32.shl (local.get $j) (i32.const 3)) (local.get $nr))
                (local.set $sp (i32.add (local.get $sp) (i32.const 1)))
                ;; its first bytes read now, so that the misses of the boxes stacked overlap
                (if (i32.ge_s (local.get $child) (i32.const 0))
                  (then
                    (drop (i32.load offset=0 (i32.add (local.get $nodes) (i32.mul (local.get $child) (i32.const 112)))))
                    (drop (i32.load offset=64 (i32.add (local.get $nodes) (i32.mul (local.get $child) (i32.const 112))))))
                  (else
                    (local.set $a (i32.and (local.get $child) (i32.const 0x7ffffff)))
                    (drop (i32.load (i32.add (local.get $items)
                      (i32.shl (select (local.get $a) (i32.const 0) (i32.lt_u (local.get $a) (local.get $itemCount))) (i32.const 2)))))))))
            (br_if $lanes (local.get $mask))))
        ;; the next entry that is not beyond the best hit
        (loop $popNext
          (br_if $done (i32.eqz (local.get $sp)))
          (local.set $sp (i32.sub (local.get $sp) (i32.const 1)))
          (local.set $word (i32.load offset=128 (i32.shl (local.get $sp) (i32.const 3))))
          (br_if $popNext (f32.gt (f32.load offset=132 (i32.shl (local.get $sp) (i32.const 3))) (local.get $thr))))
        (br $next)))
    (if (i32.ge_s (local.get $bestTri) (i32.const 0))
      (then
        (f64.store offset=0 (local.get $out) (local.get $bestT))
        (f64.store offset=8 (local.get $out) (local.get $bestU))
        (f64.store offset=16 (local.get $out) (local.get $bestV))
        (f64.store offset=24 (local.get $out) (local.get $bestW))
        (i32.store offset=32 (local.get $out) (local.get $bestTri))))
    (local.get $bestTri))

  ;; Rays 0 … $count − 1 (≤ 256; origins at 4224, directions at 10368) to results (at 16512, 40 bytes each): the
  ;; nearest hit within $tMax ($any = 0) or any hit within it ($any = 1). Returns how many hit.
  (func (export "cast") (param $count i32) (param $tMax f64) (param $any i32) (result i32)
    (local $i i32) (local $hits i32)
    (block $done
      (loop $ray
        (br_if $done (i32.ge_u (local.get $i) (local.get $count)))
        (if (i32.ge_s
              (call $cast
                (i32.add (i32.const 4224) (i32.mul (local.get $i) (i32.const 24)))
                (i32.add (i32.const 16512) (i32.mul (local.get $i) (i32.const 40)))
                (local.get $tMax) (local.get $any))
              (i32.const 0))
          (then (local.set $hits (i32.add (local.get $hits) (i32.const 1)))))
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br $ray)))
    (local.get $hits))

  ;; The bounds of triangles items[$k … $end) into lanes of $lo and $hi at 64 and 80 (x, y, z):
  ;; the exact float32 minimum and maximum of their vertices, leaving out a triangle with an
  ;; index past the vertices or a NaN coordinate (src/bvh/mesh.ts, buildMesh); +∞ / −∞ for none.
  ;; With $copy, each triangle's vertices are also written into the leaf-order copy (NaN for a
  ;; triangle with an index past the vertices, which then never hits).
  (func $leafBounds (param $k i32) (param $end i32) (param $copy i32)
    (local $positions i32) (local $indices i32) (local $indexBytes i32) (local $nv i32) (local $nt i32)
    (local $items i32) (local $leafTris i32) (local $tri i32) (local $a i32) (local $ia i32) (local $ib i32)
    (local $ic i32) (local $slot i32)
    (local $pa v128) (local $pb v128) (local $pc v128) (local $lo v128) (local $hi v128) (local $tlo v128)
    (local.set $positions (i32.load offset=0 (i32.const 0)))
    (local.set $indices (i32.load offset=4 (i32.const 0)))
    (local.set $indexBytes (i32.load offset=8 (i32.const 0)))
    (local.set $nv (i32.load offset=12 (i32.const 0)))
    (local.set $nt (i32.load offset=16 (i32.const 0)))
    (local.set $items (i32.load offset=28 (i32.const 0)))
    (local.set $leafTris (i32.load offset=36 (i32.const 0)))
    (local.set $lo (v128.const f32x4 inf inf inf inf))
    (local.set $hi (v128.const f32x4 -inf -inf -inf -inf))
    (block $done
      (loop $item
        (br_if $done (i32.ge_u (local.get $k) (local.get $end)))
        (local.set $slot (i32.add (local.get $leafTris) (i32.mul (local.get $k) (i32.const 36))))
        (local.set $tri (i32.load (i32.add (local.get $items) (i32.shl (local.get $k) (i32.const 2)))))
        (local.set $k (i32.add (local.get $k) (i32.const 1)))
        (local.set $ia (local.get $nv))
        (if (i32.lt_u (local.get $tri) (local.get $nt))
          (then
            (if (i32.eq (local.get $indexBytes) (i32.const 4))
              (then
                (local.set $a (i32.add (local.get $indices) (i32.mul (local.get $tri) (i32.const 12))))
                (local.set $ia (i32.load offset=0 (local.get $a)))
                (local.set $ib (i32.load offset=4 (local.get $a)))
                (local.set $ic (i32.load offset=8 (local.get $a))))
              (else
                (if (i32.eq (local.get $indexBytes) (i32.const 2))
                  (then
                    (local.set $a (i32.add (local.get $indices) (i32.mul (local.get $tri) (i32.const 6))))
                    (local.set $ia (i32.load16_u offset=0 (local.get $a)))
                    (local.set $ib (i32.load16_u offset=2 (local.get $a)))
                    (local.set $ic (i32.load16_u offset=4 (local.get $a))))
                  (else
                    (local.set $ia (i32.mul (local.get $tri) (i32.const 3)))
                    (local.set $ib (i32.add (local.get $ia) (i32.const 1)))
                    (local.set $ic (i32.add (local.get $ia) (i32.const 2)))))))))
        (if (i32.or (i32.or (i32.ge_u (local.get $ia) (local.get $nv)) (i32.ge_u (local.get $ib) (local.get $nv)))
              (i32.ge_u (local.get $ic) (local.get $nv)))
          (then
            (if (local.get $copy)
              (then
                (v128.store offset=0 (local.get $slot) (v128.const f32x4 nan nan nan nan))
                (v128.store offset=16 (local.get $slot) (v128.const f32x4 nan nan nan nan))
                (f32.store offset=32 (local.get $slot) (f32.const nan))))
            (br $item)))
        ;; 16 bytes a vertex: its fourth lane is the next one's x (or the bytes after the positions), unused
        (local.set $pa (v128.load (i32.add (local.get $positions) (i32.mul (local.get $ia) (i32.const 12)))))
        (local.set $pb (v128.load (i32.add (local.get $positions) (i32.mul (local.get $ib) (i32.const 12)))))
        (local.set $pc (v128.load (i32.add (local.get $positions) (i32.mul (local.get $ic) (i32.const 12)))))
        (if (local.get $copy)
          (then
            ;; twelve bytes a vertex, so that no other triangle's copy is touched
            (i64.store offset=0 (local.get $slot) (i64x2.extract_lane 0 (local.get $pa)))
            (f32.store offset=8 (local.get $slot) (f32x4.extract_lane 2 (local.get $pa)))
            (i64.store offset=12 (local.get $slot) (i64x2.extract_lane 0 (local.get $pb)))
            (f32.store offset=20 (local.get $slot) (f32x4.extract_lane 2 (local.get $pb)))
            (i64.store offset=24 (local.get $slot) (i64x2.extract_lane 0 (local.get $pc)))
            (f32.store offset=32 (local.get $slot) (f32x4.extract_lane 2 (local.get $pc)))))
        ;; f32x4.min is NaN where any operand is, -0 below +0, as Math.min
        (local.set $tlo (f32x4.min (f32x4.min (local.get $pa) (local.get $pb)) (local.get $pc)))
        (br_if $item (i32.and (i32x4.bitmask (f32x4.ne (local.get $tlo) (local.get $tlo))) (i32.const 7)))
        (local.set $lo (f32x4.min (local.get $lo) (local.get $tlo)))
        (local.set $hi (f32x4.max (local.get $hi) (f32x4.max (f32x4.max (local.get $pa) (local.get $pb)) (local.get $pc))))
        (br $item)))
    (v128.store (i32.const 64) (local.get $lo))
    (v128.store (i32.const 80) (local.get $hi)))

  ;; The leaf-order copy of every triangle's vertices, from the positions (placeMesh's leafTriangles).
  (func (export "copyTriangles")
    (call $leafBounds (i32.const 0) (i32.load offset=32 (i32.const 0)) (i32.const 1)))

  ;; The smallest (or with $max, the largest) of the four lanes of v.
  (func $reduce (param $v v128) (param $max i32) (result f32)
    (local $w v128)
    (if (local.get $max)
      (then
        (local.set $w (f32x4.max (local.get $v) (i8x16.shuffle 8 9 10 11 12 13 14 15 0 1 2 3 4 5 6 7 (local.get $v) (local.get $v))))
        (local.set $w (f32x4.max (local.get $w) (i8x16.shuffle 4 5 6 7 0 1 2 3 12 13 14 15 8 9 10 11 (local.get $w) (local.get $w)))))
      (else
        (local.set $w (f32x4.min (local.get $v) (i8x16.shuffle 8 9 10 11 12 13 14 15 0 1 2 3 4 5 6 7 (local.get $v) (local.get $v))))
        (local.set $w (f32x4.min (local.get $w) (i8x16.shuffle 4 5 6 7 0 1 2 3 12 13 14 15 8 9 10 11 (local.get $w) (local.get $w))))))
    (f32x4.extract_lane 0 (local.get $w)))

  ;; Refit (on the resident mesh): every node's child boxes recomputed from
  ;; the last node to the first (children before parents: a child's index is above its parent's),
  ;; a leaf's from its triangles ($leafBounds), an inner child's from its own four boxes. A link
  ;; that does not lead down (not a tree src/bvh/build.ts built) gets an empty box.
  (func (export "refit")
    (local $nodes i32) (local $nodeCount i32) (local $itemCount i32) (local $n i32) (local $node i32)
    (local $slot i32) (local $w i32) (local $c i32) (local $end i32)
    (local.set $nodes (i32.load offset=20 (i32.const 0)))
    (local.set $nodeCount (i32.load offset=24 (i32.const 0)))
    (local.set $itemCount (i32.load offset=32 (i32.const 0)))
    (local.set $n (local.get $nodeCount))
    (block $done
      (loop $nodeLoop
        (br_if $done (i32.eqz (local.get $n)))
        (local.set $n (i32.sub (local.get $n) (i32.const 1)))
        (local.set $node (i32.add (local.get $nodes) (i32.mul (local.get $n) (i32.const 112))))
        (local.set $slot (i32.const 0))
        (loop $slots
          (local.set $w (i32.load offset=96 (i32.add (local.get $node) (local.get $slot))))
          (if (i32.lt_s (local.get $w) (i32.const 0))
            (then
              (local.set $c (i32.and (local.get $w) (i32.const 0x7ffffff)))
              (local.set $end (i32.add (local.get $c) (i32.and (i32.shr_u (local.get $w) (i32.const 27)) (i32.const 15))))
              (if (i32.gt_u (local.get $end) (local.get $itemCount)) (then (local.set $end (local.get $itemCount))))
              (call $leafBounds (local.get $c) (local.get $end) (i32.ne (i32.load offset=36 (i32.const 0)) (i32.const 0))))
            (else
              (if (i32.and (i32.gt_u (local.get $w) (local.get $n)) (i32.lt_u (local.get $w) (local.get $nodeCount)))
                (then
                  (local.set $c (i32.add (local.get $nodes) (i32.mul (local.get $w) (i32.const 112))))
                  (v128.store (i32.const 64)
                    (f32x4.replace_lane 2
                      (f32x4.replace_lane 1
                        (f32x4.splat (call $reduce (v128.load offset=0 (local.get $c)) (i32.const 0)))
                        (call $reduce (v128.load offset=16 (local.get $c)) (i32.const 0)))
                      (call $reduce (v128.load offset=32 (local.get $c)) (i32.const 0))))
                  (v128.store (i32.const 80)
                    (f32x4.replace_lane 2
                      (f32x4.replace_lane 1
                        (f32x4.splat (call $reduce (v128.load offset=48 (local.get $c)) (i32.const 1)))
                        (call $reduce (v128.load offset=64 (local.get $c)) (i32.const 1)))
                      (call $reduce (v128.load offset=80 (local.get $c)) (i32.const 1)))))
                (else
                  (v128.store (i32.const 64) (v128.const f32x4 inf inf inf inf))
                  (v128.store (i32.const 80) (v128.const f32x4 -inf -inf -inf -inf))))))
          (local.set $c (i32.add (local.get $node) (local.get $slot)))
          (f32.store offset=0 (local.get $c) (f32.load (i32.const 64)))
          (f32.store offset=16 (local.get $c) (f32.load (i32.const 68)))
          (f32.store offset=32 (local.get $c) (f32.load (i32.const 72)))
          (f32.store offset=48 (local.get $c) (f32.load (i32.const 80)))
          (f32.store offset=64 (local.get $c) (f32.load (i32.const 84)))
          (f32.store offset=80 (local.get $c) (f32.load (i32.const 88)))
          (local.set $slot (i32.add (local.get $slot) (i32.const 4)))
          (br_if $slots (i32.lt_u (local.get $slot) (i32.const 16))))
        (br $nodeLoop))))

  ;; The closest point of segment a–b to p (src/bvh/closest.ts, onSegment): its squared distance
  ;; and the point.
  (func $onSegment (param $px f64) (param $py f64) (param $pz f64) (param $ax f64) (param $ay f64) (param $az f64)
    (param $bx f64) (param $by f64) (param $bz f64) (result f64 f64 f64 f64)
    (local $ex f64) (local $ey f64) (local $ez f64) (local $len2 f64) (local $s f64)
    (local $qx f64) (local $qy f64) (local $qz f64)
    (local.set $ex (f64.sub (local.get $bx) (local.get $ax)))
    (local.set $ey (f64.sub (local.get $by) (local.get $ay)))
    (local.set $ez (f64.sub (local.get $bz) (local.get $az)))
    (local.set $len2
      (f64.add (f64.add (f64.mul (local.get $ex) (local.get $ex)) (f64.mul (local.get $ey) (local.get $ey)))
        (f64.mul (local.get $ez) (local.get $ez))))
    (local.set $s
      (if (result f64) (f64.gt (local.get $len2) (f64.const 0))
        (then
          (f64.div
            (f64.add
              (f64.add
                (f64.mul (f64.sub (local.get $px) (local.get $ax)) (local.get $ex))
                (f64.mul (f64.sub (local.get $py) (local.get $ay)) (local.get $ey)))
              (f64.mul (f64.sub (local.get $pz) (local.get $az)) (local.get $ez)))
            (local.get $len2)))
        (else (f64.const 0))))
    (local.set $s (select (f64.min (local.get $s) (f64.const 1)) (f64.const 0) (f64.gt (local.get $s) (f64.const 0))))
    (local.set $qx (f64.add (local.get $ax) (f64.mul (local.get $s) (local.get $ex))))
    (local.set $qy (f64.add (local.get $ay) (f64.mul (local.get $s) (local.get $ey))))
    (local.set $qz (f64.add (local.get $az) (f64.mul (local.get $s) (local.get $ez))))
    (f64.add
      (f64.add
        (f64.mul (f64.sub (local.get $px) (local.get $qx)) (f64.sub (local.get $px) (local.get $qx)))
        (f64.mul (f64.sub (local.get $py) (local.get $qy)) (f64.sub (local.get $py) (local.get $qy))))
      (f64.mul (f64.sub (local.get $pz) (local.get $qz)) (f64.sub (local.get $pz) (local.get $qz))))
    (local.get $qx) (local.get $qy) (local.get $qz))

  ;; The closest point of triangle abc to p (src/bvh/closest.ts, closestOnTriangle, operation for
  ;; operation): its squared distance and the point.
  (func $closestOnTriangle (param $px f64) (param $py f64) (param $pz f64) (param $ax f64) (param $ay f64) (param $az f64)
    (param $bx f64) (param $by f64) (param $bz f64) (param $cx f64) (param $cy f64) (param $cz f64) (result f64 f64 f64 f64)
    (local $abx f64) (local $aby f64) (local $abz f64) (local $acx f64) (local $acy f64) (local $acz f64)
    (local $apx f64) (local $apy f64) (local $apz f64) (local $bpx f64) (local $bpy f64) (local $bpz f64)
    (local $cpx f64) (local $cpy f64) (local $cpz f64)
    (local $d1 f64) (local $d2 f64) (local $d3 f64) (local $d4 f64) (local $d5 f64) (local $d6 f64)
    (local $va f64) (local $vb f64) (local $vc f64) (local $v f64) (local $w f64) (local $sum f64)
    (local $qx f64) (local $qy f64) (local $qz f64)
    (local $best f64) (local $x f64) (local $y f64) (local $z f64) (local $e f64) (local $ex f64) (local $ey f64) (local $ez f64)
    (local.set $abx (f64.sub (local.get $bx) (local.get $ax)))
    (local.set $aby (f64.sub (local.get $by) (local.get $ay)))
    (local.set $abz (f64.sub (local.get $bz) (local.get $az)))
    (local.set $acx (f64.sub (local.get $cx) (local.get $ax)))
    (local.set $acy (f64.sub (local.get $cy) (local.get $ay)))
    (local.set $acz (f64.sub (local.get $cz) (local.get $az)))
    (local.set $apx (f64.sub (local.get $px) (local.get $ax)))
    (local.set $apy (f64.sub (local.get $py) (local.get $ay)))
    (local.set $apz (f64.sub (local.get $pz) (local.get $az)))
    (local.set $d1 (f64.add (f64.add (f64.mul (local.get $abx) (local.get $apx)) (f64.mul (local.get $aby) (local.get $apy)))
      (f64.mul (local.get $abz) (local.get $apz))))
    (local.set $d2 (f64.add (f64.add (f64.mul (local.get $acx) (local.get $apx)) (f64.mul (local.get $acy) (local.get $apy)))
      (f64.mul (local.get $acz) (local.get $apz))))
    (block $found
      (if (i32.and (f64.le (local.get $d1) (f64.const 0)) (f64.le (local.get $d2) (f64.const 0)))
        (then
          (local.set $qx (local.get $ax))
          (local.set $qy (local.get $ay))
          (local.set $qz (local.get $az))
          (br $found)))
      (local.set $bpx (f64.sub (local.get $px) (local.get $bx)))
      (local.set $bpy (f64.sub (local.get $py) (local.get $by)))
      (local.set $bpz (f64.sub (local.get $pz) (local.get $bz)))
      (local.set $d3 (f64.add (f64.add (f64.mul (local.get $abx) (local.get $bpx)) (f64.mul (local.get $aby) (local.get $bpy)))
        (f64.mul (local.get $abz) (local.get $bpz))))
      (local.set $d4 (f64.add (f64.add (f64.mul (local.get $acx) (local.get $bpx)) (f64.mul (local.get $acy) (local.get $bpy)))
        (f64.mul (local.get $acz) (local.get $bpz))))
      (local.set $cpx (f64.sub (local.get $px) (local.get $cx)))
      (local.set $cpy (f64.sub (local.get $py) (local.get $cy)))
      (local.set $cpz (f64.sub (local.get $pz) (local.get $cz)))
      (local.set $d5 (f64.add (f64.add (f64.mul (local.get $abx) (local.get $cpx)) (f64.mul (local.get $aby) (local.get $cpy)))
        (f64.mul (local.get $abz) (local.get $cpz))))
      (local.set $d6 (f64.add (f64.add (f64.mul (local.get $acx) (local.get $cpx)) (f64.mul (local.get $acy) (local.get $cpy)))
        (f64.mul (local.get $acz) (local.get $cpz))))
      (local.set $vc (f64.sub (f64.mul (local.get $d1) (local.get $d4)) (f64.mul (local.get $d3) (local.get $d2))))
      (local.set $vb (f64.sub (f64.mul (local.get $d5) (local.get $d2)) (f64.mul (local.get $d1) (local.get $d6))))
      (local.set $va (f64.sub (f64.mul (local.get $d3) (local.get $d6)) (f64.mul (local.get $d5) (local.get $d4))))
      (if (i32.and (f64.ge (local.get $d3) (f64.const 0)) (f64.le (local.get $d4) (local.get $d3)))
        (then
          (local.set $qx (local.get $bx))
          (local.set $qy (local.get $by))
          (local.set $qz (local.get $bz))
          (br $found)))
      (if (i32.and (i32.and (f64.le (local.get $vc) (f64.const 0)) (f64.ge (local.get $d1) (f64.const 0)))
            (f64.le (local.get $d3) (f64.const 0)))
        (then
          (local.set $v (f64.div (local.get $d1) (f64.sub (local.get $d1) (local.get $d3))))
          (local.set $qx (f64.add (local.get $ax) (f64.mul (local.get $v) (local.get $abx))))
          (local.set $qy (f64.add (local.get $ay) (f64.mul (local.get $v) (local.get $aby))))
          (local.set $qz (f64.add (local.get $az) (f64.mul (local.get $v) (local.get $abz))))
          (br $found)))
      (if (i32.and (f64.ge (local.get $d6) (f64.const 0)) (f64.le (local.get $d5) (local.get $d6)))
        (then
          (local.set $qx (local.get $cx))
          (local.set $qy (local.get $cy))
          (local.set $qz (local.get $cz))
          (br $found)))
      (if (i32.and (i32.and (f64.le (local.get $vb) (f64.const 0)) (f64.ge (local.get $d2) (f64.const 0)))
            (f64.le (local.get $d6) (f64.const 0)))
        (then
          (local.set $w (f64.div (local.get $d2) (f64.sub (local.get $d2) (local.get $d6))))
          (local.set $qx (f64.add (local.get $ax) (f64.mul (local.get $w) (local.get $acx))))
          (local.set $qy (f64.add (local.get $ay) (f64.mul (local.get $w) (local.get $acy))))
          (local.set $qz (f64.add (local.get $az) (f64.mul (local.get $w) (local.get $acz))))
          (br $found)))
      (if (i32.and (i32.and (f64.le (local.get $va) (f64.const 0)) (f64.ge (f64.sub (local.get $d4) (local.get $d3)) (f64.const 0)))
            (f64.ge (f64.sub (local.get $d5) (local.get $d6)) (f64.const 0)))
        (then
          (local.set $w (f64.div (f64.sub (local.get $d4) (local.get $d3))
            (f64.add (f64.sub (local.get $d4) (local.get $d3)) (f64.sub (local.get $d5) (local.get $d6)))))
          (local.set $qx (f64.add (local.get $bx) (f64.mul (local.get $w) (f64.sub (local.get $cx) (local.get $bx)))))
          (local.set $qy (f64.add (local.get $by) (f64.mul (local.get $w) (f64.sub (local.get $cy) (local.get $by)))))
          (local.set $qz (f64.add (local.get $bz) (f64.mul (local.get $w) (f64.sub (local.get $cz) (local.get $bz)))))
          (br $found)))
      (local.set $sum (f64.add (f64.add (local.get $va) (local.get $vb)) (local.get $vc)))
      (if (i32.eqz (i32.and (f64.gt (local.get $sum) (f64.const 0)) (f64.lt (local.get $sum) (f64.const inf))))
        (then
          ;; a zero-area triangle: the closest of its edges' points (the first among equals);
          ;; NaN where a vertex has a NaN coordinate (src/bvh/closest.ts, degenerateClosest)
          (if (i32.or (i32.or
                (f64.ne (f64.add (f64.add (local.get $ax) (local.get $ay)) (local.get $az))
                  (f64.add (f64.add (local.get $ax) (local.get $ay)) (local.get $az)))
                (f64.ne (f64.add (f64.add (local.get $bx) (local.get $by)) (local.get $bz))
                  (f64.add (f64.add (local.get $bx) (local.get $by)) (local.get $bz))))
                (f64.ne (f64.add (f64.add (local.get $cx) (local.get $cy)) (local.get $cz))
                  (f64.add (f64.add (local.get $cx) (local.get $cy)) (local.get $cz))))
            (then (return (f64.const nan) (local.get $px) (local.get $py) (local.get $pz))))
          (call $onSegment (local.get $px) (local.get $py) (local.get $pz)
            (local.get $ax) (local.get $ay) (local.get $az) (local.get $bx) (local.get $by) (local.get $bz))
          (local.set $z) (local.set $y) (local.set $x) (local.set $best)
          (call $onSegment (local.get $px) (local.get $py) (local.get $pz)
            (local.get $bx) (local.get $by) (local.get $bz) (local.get $cx) (local.get $cy) (local.get $cz))
          (local.set $ez) (local.set $ey) (local.set $ex) (local.set $e)
          (if (f64.lt (local.get $e) (local.get $best))
            (then
              (local.set $best (local.get $e))
              (local.set $x (local.get $ex))
              (local.set $y (local.get $ey))
              (local.set $z (local.get $ez))))
          (call $onSegment (local.get $px) (local.get $py) (local.get $pz)
            (local.get $cx) (local.get $cy) (local.get $cz) (local.get $ax) (local.get $ay) (local.get $az))
          (local.set $ez) (local.set $ey) (local.set $ex) (local.set $e)
          (if (f64.lt (local.get $e) (local.get $best))
            (then (return (local.get $e) (local.get $ex) (local.get $ey) (local.get $ez))))
          (return (local.get $best) (local.get $x) (local.get $y) (local.get $z))))
      (local.set $v (f64.div (local.get $vb) (local.get $sum)))
      (local.set $w (f64.div (local.get $vc) (local.get $sum)))
      (local.set $qx (f64.add (f64.add (local.get $ax) (f64.mul (local.get $abx) (local.get $v))) (f64.mul (local.get $acx) (local.get $w))))
      (local.set $qy (f64.add (f64.add (local.get $ay) (f64.mul (local.get $aby) (local.get $v))) (f64.mul (local.get $acy) (local.get $w))))
      (local.set $qz (f64.add (f64.add (local.get $az) (f64.mul (local.get $abz) (local.get $v))) (f64.mul (local.get $acz) (local.get $w)))))
    ;; into the triangle's box (what rounding may have left)
    (local.set $qx (f64.min (f64.max (local.get $qx) (f64.min (f64.min (local.get $ax) (local.get $bx)) (local.get $cx)))
      (f64.max (f64.max (local.get $ax) (local.get $bx)) (local.get $cx))))
    (local.set $qy (f64.min (f64.max (local.get $qy) (f64.min (f64.min (local.get $ay) (local.get $by)) (local.get $cy)))
      (f64.max (f64.max (local.get $ay) (local.get $by)) (local.get $cy))))
    (local.set $qz (f64.min (f64.max (local.get $qz) (f64.min (f64.min (local.get $az) (local.get $bz)) (local.get $cz)))
      (f64.max (f64.max (local.get $az) (local.get $bz)) (local.get $cz))))
    (f64.add
      (f64.add
        (f64.mul (f64.sub (local.get $px) (local.get $qx)) (f64.sub (local.get $px) (local.get $qx)))
        (f64.mul (f64.sub (local.get $py) (local.get $qy)) (f64.sub (local.get $py) (local.get $qy))))
      (f64.mul (f64.sub (local.get $pz) (local.get $qz)) (f64.sub (local.get $pz) (local.get $qz))))
    (local.get $qx) (local.get $qy) (local.get $qz))

  ;; The closest point of the mesh to the point at 4224 (three f64), within $maxDistance: its
  ;; squared distance, x, y, z (f64) and triangle (i32) at 16512, the triangle returned (−1 for
  ;; none within reach, −2 for a point the caller must answer in JavaScript: not finite, or a
  ;; scale outside 2⁻⁶⁰ … 2⁶⁰). The best-first traversal of src/bvh/closest.ts: a node's four
  ;; boxes at once, their squared distances in float32 from the point moved by ±w, w = 2⁻¹⁸·M,
  ;; which the roundings of float32 (at most 2⁻²¹·M) cannot undo, so a box is passed over only
  ;; if every point of it is farther than the nearest triangle so far; each triangle by
  ;; closestOnTriangle in float64, the lowest number among equal squared distances.
  (func (export "closest") (param $maxDistance f64) (result i32)
    (local $positions i32) (local $indices i32) (local $indexBytes i32) (local $nv i32) (local $nt i32)
    (local $nodes i32) (local $nodeCount i32) (local $items i32) (local $itemCount i32) (local $leafTris i32)
    (local $px f64) (local $py f64) (local $pz f64) (local $m f64) (local $e f64) (local $wide f64) (local $a i32)
    (local $loX v128) (local $loY v128) (local $loZ v128) (local $hiX v128) (local $hiY v128) (local $hiZ v128)
    (local $dx v128) (local $dy v128) (local $dz v128) (local $d2 v128) (local $lim4 v128) (local $lim f32)
    (local $bound2 f64) (local $word i32) (local $node i32) (local $mask i32) (local $sp i32) (local $base i32)
    (local $visits i32) (local $lane i32) (local $child i32) (local $nr f32) (local $j i32)
    (local $k i32) (local $end i32) (local $tri i32) (local $ia i32) (local $ib i32) (local $ic i32)
    (local $pa i32) (local $pb i32) (local $pc i32)
    (local $ax f64) (local $ay f64) (local $az f64) (local $bx f64) (local $by f64) (local $bz f64)
    (local $cx f64) (local $cy f64) (local $cz f64) (local $bdx f64) (local $bdy f64) (local $bdz f64)
    (local $d f64) (local $qx f64) (local $qy f64) (local $qz f64)
    (local $bestD f64) (local $bestX f64) (local $bestY f64) (local $bestZ f64) (local $bestTri i32)
    (local.set $positions (i32.load offset=0 (i32.const 0)))
    (local.set $indices (i32.load offset=4 (i32.const 0)))
    (local.set $indexBytes (i32.load offset=8 (i32.const 0)))
    (local.set $nv (i32.load offset=12 (i32.const 0)))
    (local.set $nt (i32.load offset=16 (i32.const 0)))
    (local.set $nodes (i32.load offset=20 (i32.const 0)))
    (local.set $nodeCount (i32.load offset=24 (i32.const 0)))
    (local.set $items (i32.load offset=28 (i32.const 0)))
    (local.set $itemCount (i32.load offset=32 (i32.const 0)))
    (local.set $leafTris (i32.load offset=36 (i32.const 0)))
    (local.set $px (f64.load offset=4224 (i32.const 0)))
    (local.set $py (f64.load offset=4232 (i32.const 0)))
    (local.set $pz (f64.load offset=4240 (i32.const 0)))
    (local.set $bestD (f64.const inf))
    (local.set $bestTri (i32.const -1))
    (i32.store offset=16544 (i32.const 0) (i32.const -2))
    ;; the scale M, as the rays' (the point in the origin's place)
    (loop $scale
      (local.set $e (f64.abs (f64.load offset=4224 (i32.shl (local.get $a) (i32.const 3)))))
      (local.set $e (f64.add (local.get $e)
        (f64.max (f64.const 0) (call $rootExtent (i32.add (local.get $nodes) (i32.shl (local.get $a) (i32.const 4)))))))
      (if (i32.eqz (f64.le (local.get $e) (local.get $m))) (then (local.set $m (local.get $e))))
      (local.set $a (i32.add (local.get $a) (i32.const 1)))
      (br_if $scale (i32.lt_u (local.get $a) (i32.const 3))))
    (if (i32.eqz (i32.and (f64.ge (local.get $m) (f64.const 0x1p-60)) (f64.le (local.get $m) (f64.const 0x1p60))))
      (then (return (i32.const -2))))
    (i32.store offset=16544 (i32.const 0) (i32.const -1))
    ;; src/bvh/closest.ts: a bound a little above maxDistance² (NaN: nothing is within it)
    (local.set $bound2 (f64.mul (f64.mul (local.get $maxDistance) (local.get $maxDistance)) (f64.const 0x1.0000000001p0)))
    (if (f64.ne (local.get $bound2) (local.get $bound2)) (then (return (i32.const -1))))
    (local.set $wide (f64.mul (f64.const 0x1p-18) (local.get $m)))
    ;; min − (p + w) and (p − w) − max per axis: the distance to the box widened by w
    (local.set $loX (f32x4.splat (f32.demote_f64 (f64.add (local.get $px) (local.get $wide)))))
    (local.set $loY (f32x4.splat (f32.demote_f64 (f64.add (local.get $py) (local.get $wide)))))
    (local.set $loZ (f32x4.splat (f32.demote_f64 (f64.add (local.get $pz) (local.get $wide)))))
    (local.set $hiX (f32x4.splat (f32.demote_f64 (f64.sub (local.get $px) (local.get $wide)))))
    (local.set $hiY (f32x4.splat (f32.demote_f64 (f64.sub (local.get $py) (local.get $wide)))))
    (local.set $hiZ (f32x4.splat (f32.demote_f64 (f64.sub (local.get $pz) (local.get $wide)))))
    (local.set $lim (f32.demote_f64 (f64.mul (local.get $bound2) (f64.const 0x1.00001p0))))
    (local.set $lim4 (f32x4.splat (local.get $lim)))
    (block $done
      (loop $next
        (block $pop
          (if (i32.lt_s (local.get $word) (i32.const 0))
            (then
              (local.set $k (i32.and (local.get $word) (i32.const 0x7ffffff)))
              (local.set $end (i32.add (local.get $k) (i32.and (i32.shr_u (local.get $word) (i32.const 27)) (i32.const 15))))
              (if (i32.gt_u (local.get $end) (local.get $itemCount)) (then (local.set $end (local.get $itemCount))))
              (block $leafDone
                (loop $item
                  (br_if $leafDone (i32.ge_u (local.get $k) (local.get $end)))
                  (local.set $tri (i32.load (i32.add (local.get $items) (i32.shl (local.get $k) (i32.const 2)))))
                  (local.set $k (i32.add (local.get $k) (i32.const 1)))
                  (br_if $item (i32.ge_u (local.get $tri) (local.get $nt)))
                  (if (local.get $leafTris)
                    (then
                      (local.set $pa (i32.add (local.get $leafTris) (i32.mul (i32.sub (local.get $k) (i32.const 1)) (i32.const 36))))
                      (local.set $pb (i32.add (local.get $pa) (i32.const 12)))
                      (local.set $pc (i32.add (local.get $pa) (i32.const 24))))
                    (else
                      (if (i32.eq (local.get $indexBytes) (i32.const 4))
                        (then
                          (local.set $a (i32.add (local.get $indices) (i32.mul (local.get $tri) (i32.const 12))))
                          (local.set $ia (i32.load offset=0 (local.get $a)))
                          (local.set $ib (i32.load offset=4 (local.get $a)))
                          (local.set $ic (i32.load offset=8 (local.get $a))))
                        (else
                          (if (i32.eq (local.get $indexBytes) (i32.const 2))
                            (then
                              (local.set $a (i32.add (local.get $indices) (i32.mul (local.get $tri) (i32.const 6))))
                              (local.set $ia (i32.load16_u offset=0 (local.get $a)))
                              (local.set $ib (i32.load16_u offset=2 (local.get $a)))
                              (local.set $ic (i32.load16_u offset=4 (local.get $a))))
                            (else
                              (local.set $ia (i32.mul (local.get $tri) (i32.const 3)))
                              (local.set $ib (i32.add (local.get $ia) (i32.const 1)))
                              (local.set $ic (i32.add (local.get $ia) (i32.const 2)))))))
                      (br_if $item
                        (i32.or (i32.or (i32.ge_u (local.get $ia) (local.get $nv)) (i32.ge_u (local.get $ib) (local.get $nv)))
                          (i32.ge_u (local.get $ic) (local.get $nv))))
                      (local.set $pa (i32.add (local.get $positions) (i32.mul (local.get $ia) (i32.const 12))))
                      (local.set $pb (i32.add (local.get $positions) (i32.mul (local.get $ib) (i32.const 12))))
                      (local.set $pc (i32.add (local.get $positions) (i32.mul (local.get $ic) (i32.const 12))))))
                  (local.set $ax (f64.promote_f32 (f32.load offset=0 (local.get $pa))))
                  (local.set $ay (f64.promote_f32 (f32.load offset=4 (local.get $pa))))
                  (local.set $az (f64.promote_f32 (f32.load offset=8 (local.get $pa))))
                  (local.set $bx (f64.promote_f32 (f32.load offset=0 (local.get $pb))))
                  (local.set $by (f64.promote_f32 (f32.load offset=4 (local.get $pb))))
                  (local.set $bz (f64.promote_f32 (f32.load offset=8 (local.get $pb))))
                  (local.set $cx (f64.promote_f32 (f32.load offset=0 (local.get $pc))))
                  (local.set $cy (f64.promote_f32 (f32.load offset=4 (local.get $pc))))
                  (local.set $cz (f64.promote_f32 (f32.load offset=8 (local.get $pc))))
                  ;; src/bvh/closest.ts, leafClosest: the triangle's box first
                  (local.set $bdx (f64.max (f64.max
                    (f64.sub (f64.min (f64.min (local.get $ax) (local.get $bx)) (local.get $cx)) (local.get $px))
                    (f64.sub (local.get $px) (f64.max (f64.max (local.get $ax) (local.get $bx)) (local.get $cx)))) (f64.const 0)))
                  (local.set $bdy (f64.max (f64.max
                    (f64.sub (f64.min (f64.min (local.get $ay) (local.get $by)) (local.get $cy)) (local.get $py))
                    (f64.sub (local.get $py) (f64.max (f64.max (local.get $ay) (local.get $by)) (local.get $cy)))) (f64.const 0)))
                  (local.set $bdz (f64.max (f64.max
                    (f64.sub (f64.min (f64.min (local.get $az) (local.get $bz)) (local.get $cz)) (local.get $pz))
                    (f64.sub (local.get $pz) (f64.max (f64.max (local.get $az) (local.get $bz)) (local.get $cz)))) (f64.const 0)))
                  (br_if $item
                    (f64.gt
                      (f64.mul
                        (f64.add (f64.add (f64.mul (local.get $bdx) (local.get $bdx)) (f64.mul (local.get $bdy) (local.get $bdy)))
                          (f64.mul (local.get $bdz) (local.get $bdz)))
                        (f64.const 0x1.fffffffffffep-1))
                      (local.get $bestD)))
                  (call $closestOnTriangle (local.get $px) (local.get $py) (local.get $pz)
                    (local.get $ax) (local.get $ay) (local.get $az) (local.get $bx) (local.get $by) (local.get $bz)
                    (local.get $cx) (local.get $cy) (local.get $cz))
                  (local.set $qz) (local.set $qy) (local.set $qx) (local.set $d)
                  ;; a NaN coordinate gives NaN, which is never nearer
                  (br_if $item
                    (i32.eqz
                      (i32.or (f64.lt (local.get $d) (local.get $bestD))
                        (i32.and (f64.eq (local.get $d) (local.get $bestD)) (i32.lt_s (local.get $tri) (local.get $bestTri))))))
                  (local.set $bestD (local.get $d))
                  (local.set $bestX (local.get $qx))
                  (local.set $bestY (local.get $qy))
                  (local.set $bestZ (local.get $qz))
                  (local.set $bestTri (local.get $tri))
                  (local.set $lim
                    (f32.min (local.get $lim) (f32.demote_f64 (f64.mul (local.get $d) (f64.const 0x1.00001p0)))))
                  (local.set $lim4 (f32x4.splat (local.get $lim)))
                  (br $item)))
              (br $pop)))
          (local.set $visits (i32.add (local.get $visits) (i32.const 1)))
          (br_if $done (i32.gt_u (local.get $visits) (local.get $nodeCount)))
          (local.set $node (i32.add (local.get $nodes) (i32.mul (local.get $word) (i32.const 112))))
          (local.set $dx (f32x4.pmax (f32x4.pmax (f32x4.sub (v128.load offset=0 (local.get $node)) (local.get $loX))
            (f32x4.sub (local.get $hiX) (v128.load offset=48 (local.get $node)))) (v128.const i32x4 0 0 0 0)))
          (local.set $dy (f32x4.pmax (f32x4.pmax (f32x4.sub (v128.load offset=16 (local.get $node)) (local.get $loY))
            (f32x4.sub (local.get $hiY) (v128.load offset=64 (local.get $node)))) (v128.const i32x4 0 0 0 0)))
          (local.set $dz (f32x4.pmax (f32x4.pmax (f32x4.sub (v128.load offset=32 (local.get $node)) (local.get $loZ))
            (f32x4.sub (local.get $hiZ) (v128.load offset=80 (local.get $node)))) (v128.const i32x4 0 0 0 0)))
          (local.set $d2 (f32x4.add (f32x4.add (f32x4.mul (local.get $dx) (local.get $dx)) (f32x4.mul (local.get $dy) (local.get $dy)))
            (f32x4.mul (local.get $dz) (local.get $dz))))
          ;; within reach, and not an empty slot (whose infinite distance an infinite bound would let in)
          (local.set $mask
            (i32x4.bitmask
              (v128.and (f32x4.le (local.get $d2) (local.get $lim4))
                (i32x4.ne (v128.load offset=96 (local.get $node)) (v128.const i32x4 0x80000000 0x80000000 0x80000000 0x80000000)))))
          (br_if $pop (i32.eqz (local.get $mask)))
          (br_if $done (i32.gt_u (local.get $sp) (i32.const 508)))
          (v128.store (i32.const 64) (local.get $d2))
          (local.set $base (local.get $sp))
          (loop $lanes
            (local.set $lane (i32.shl (i32.ctz (local.get $mask)) (i32.const 2)))
            (local.set $mask (i32.and (local.get $mask) (i32.sub (local.get $mask) (i32.const 1))))
            (local.set $child (i32.load offset=96 (i32.add (local.get $node) (local.get $lane))))
            (local.set $nr (f32.load offset=64 (local.get $lane)))
            (if (i32.or (i32.lt_s (local.get $child) (i32.const 0))
                  (i32.and (i32.gt_s (local.get $child) (local.get $word)) (i32.lt_s (local.get $child) (local.get $nodeCount))))
              (then
                ;; sorted by distance, the nearest on top
                (local.set $j (local.get $sp))
                (block $placed
                  (loop $shift
                    (br_if $placed (i32.le_u (local.get $j) (local.get $base)))
                    (br_if $placed
                      (i32.eqz (f32.lt (f32.load offset=124 (i32.shl (local.get $j) (i32.const 3))) (local.get $nr))))
                    (i64.store offset=128 (i32.shl (local.get $j) (i32.const 3))
                      (i64.load offset=120 (i32.shl (local.get $j) (i32.const 3))))
                    (local.set $j (i32.sub (local.get $j) (i32.const 1)))
                    (br $shift)))
                (i32.store offset=128 (i32.shl (local.get $j) (i32.const 3)) (local.get $child))
                (f32.store offset=132 (i32.shl (local.get $j) (i32.const 3)) (local.get $nr))
                (local.set $sp (i32.add (local.get $sp) (i32.const 1)))))
            (br_if $lanes (local.get $mask))))
        (loop $popNext
          (br_if $done (i32.eqz (local.get $sp)))
          (local.set $sp (i32.sub (local.get $sp) (i32.const 1)))
          (local.set $word (i32.load offset=128 (i32.shl (local.get $sp) (i32.const 3))))
          (br_if $popNext (f32.gt (f32.load offset=132 (i32.shl (local.get $sp) (i32.const 3))) (local.get $lim))))
        (br $next)))
    (if (i32.ge_s (local.get $bestTri) (i32.const 0))
      (then
        (f64.store offset=16512 (i32.const 0) (local.get $bestD))
        (f64.store offset=16520 (i32.const 0) (local.get $bestX))
        (f64.store offset=16528 (i32.const 0) (local.get $bestY))
        (f64.store offset=16536 (i32.const 0) (local.get $bestZ))
        (i32.store offset=16544 (i32.const 0) (local.get $bestTri))))
    (local.get $bestTri))

  ;; --- box trees (src/bvh/boxes.ts): the resident boxes at the header's first word (24 bytes a
  ;; box: cx, cy, cz, ex, ey, ez as f32), their visibility flags (a byte a box) at word 10 ---

  ;; Writes $value into the flags of every box below child word $w (a leaf or a whole subtree)
  ;; that is below $n; returns how many. Its own stack, after the traversal's (at 2176: 256 entries).
  (func $markAll (param $w i32) (param $n i32) (param $value i32) (result i32)
    (local $nodes i32) (local $nodeCount i32) (local $items i32) (local $itemCount i32) (local $flags i32)
    (local $sp i32) (local $k i32) (local $end i32) (local $b i32) (local $c i32) (local $slot i32) (local $written i32)
    (local.set $nodes (i32.load offset=20 (i32.const 0)))
    (local.set $nodeCount (i32.load offset=24 (i32.const 0)))
    (local.set $items (i32.load offset=28 (i32.const 0)))
    (local.set $itemCount (i32.load offset=32 (i32.const 0)))
    (local.set $flags (i32.load offset=40 (i32.const 0)))
    ;; a link past the nodes (not a tree src/bvh/build.ts built) accepts nothing
    (if (i32.and (i32.ge_s (local.get $w) (i32.const 0)) (i32.ge_s (local.get $w) (local.get $nodeCount)))
      (then (return (i32.const 0))))
    (block $done
      (loop $next
        (if (i32.lt_s (local.get $w) (i32.const 0))
          (then
            (local.set $k (i32.and (local.get $w) (i32.const 0x7ffffff)))
            (local.set $end (i32.add (local.get $k) (i32.and (i32.shr_u (local.get $w) (i32.const 27)) (i32.const 15))))
            (if (i32.gt_u (local.get $end) (local.get $itemCount)) (then (local.set $end (local.get $itemCount))))
            (block $leafDone
              (loop $item
                (br_if $leafDone (i32.ge_u (local.get $k) (local.get $end)))
                (local.set $b (i32.load (i32.add (local.get $items) (i32.shl (local.get $k) (i32.const 2)))))
                (local.set $k (i32.add (local.get $k) (i32.const 1)))
                (br_if $item (i32.ge_u (local.get $b) (local.get $n)))
                (i32.store8 (i32.add (local.get $flags) (local.get $b)) (local.get $value))
                (local.set $written (i32.add (local.get $written) (i32.const 1)))
                (br $item))))
          (else
            (local.set $slot (i32.const 0))
            (loop $slots
              (local.set $c (i32.load offset=96 (i32.add (i32.add (local.get $nodes) (i32.mul (local.get $w) (i32.const 112))) (local.get $slot))))
              ;; not an empty slot, and a leaf or a node below this one; the stack bounded
              (if (i32.and
                    (i32.and (i32.ne (local.get $c) (i32.const 0x80000000)) (i32.lt_u (local.get $sp) (i32.const 256)))
                    (i32.or (i32.lt_s (local.get $c) (i32.const 0))
                      (i32.and (i32.gt_s (local.get $c) (local.get $w)) (i32.lt_s (local.get $c) (local.get $nodeCount)))))
                (then
                  (i32.store offset=2176 (i32.shl (local.get $sp) (i32.const 2)) (local.get $c))
                  (local.set $sp (i32.add (local.get $sp) (i32.const 1)))))
              (local.set $slot (i32.add (local.get $slot) (i32.const 4)))
              (br_if $slots (i32.lt_u (local.get $slot) (i32.const 16))))))
        (br_if $done (i32.eqz (local.get $sp)))
        (local.set $sp (i32.sub (local.get $sp) (i32.const 1)))
        (local.set $w (i32.load offset=2176 (i32.shl (local.get $sp) (i32.const 2))))
        (br $next)))
    (local.get $written))

  ;; Frustum culling of the resident boxes' first $n against six planes (24 f64 at 4224, a, b, c,
  ;; d each): their flags (1: may be visible, 0: wholly outside a plane) are batch.cullBoxes' js
  ;; answers, bit for bit ($scaleN and $scaleD: the planes' scales, src/box-tests.ts planeScales);
  ;; returns how many are visible. Each node's four boxes are tested at once per plane in float32
  ;; with a margin of 2⁻¹⁸ of the magnitudes (N · (mx + my + mz) + D, mx the largest |coordinate|
  ;; of the box) plus 2⁻¹²⁰: a box culled by it (its positive vertex outside) has every box below
  ;; it outside in float64 too, beyond the leaves' widening (2⁻⁴⁸ of the same), and a plane its
  ;; negative vertex is inside of (by it) keeps every box below it; the others are opened, down to
  ;; the leaves, whose boxes get batch.cullBoxes' float64 test over the planes that remain.
  ;;
  ;; $mode 1: the flags start at 0 and each box kept gets its 1 (accepted subtrees walked);
  ;; $mode 2: they start at 1 and each box culled gets its 0 (culled subtrees walked), for a
  ;; view that keeps most boxes (the caller chooses, by $mode 0's counts: it writes nothing and
  ;; leaves at 96 the number of boxes in accepted subtrees and at 100 in culled ones, from the
  ;; subtree sizes at the header's word 11, one i32 a node). Returns how many are visible
  ;; (mode 1), how many got a 0 (mode 2), or 0 (mode 0).
  (func (export "cullBoxes") (param $n i32) (param $mode i32) (param $scaleN f64) (param $scaleD f64) (result i32)
    (local $boxes i32) (local $nodes i32) (local $nodeCount i32) (local $items i32) (local $itemCount i32)
    (local $flags i32) (local $visible i32) (local $sp i32) (local $word i32) (local $mask i32) (local $visits i32)
    (local $node i32) (local $j i32) (local $bit i32) (local $pa i32)
    (local $a f32) (local $b f32) (local $c f32) (local $d f32)
    (local $mx v128) (local $my v128) (local $mz v128) (local $pvx v128) (local $pvy v128) (local $pvz v128)
    (local $nvx v128) (local $nvy v128) (local $nvz v128) (local $margin v128) (local $outer v128) (local $inner v128)
    (local $culled v128) (local $left v128) (local $lane i32) (local $w i32) (local $l i32)
    (local $k i32) (local $end i32) (local $q i32) (local $bx i32) (local $p i32) (local $out i32)
    (local $x f64) (local $y f64) (local $z f64) (local $ex f64) (local $ey f64) (local $ez f64)
    (local $pa64 f64) (local $pb64 f64) (local $pc64 f64) (local $sizes i32) (local $size i32)
    (local $accepted i32) (local $rejected i32) (local $dist f64) (local $wb f64) (local $widened i32)
    (local.set $boxes (i32.load offset=0 (i32.const 0)))
    (local.set $sizes (i32.load offset=44 (i32.const 0)))
    (local.set $nodes (i32.load offset=20 (i32.const 0)))
    (local.set $nodeCount (i32.load offset=24 (i32.const 0)))
    (local.set $items (i32.load offset=28 (i32.const 0)))
    (local.set $itemCount (i32.load offset=32 (i32.const 0)))
    (local.set $flags (i32.load offset=40 (i32.const 0)))
    (if (i32.gt_u (local.get $n) (local.get $itemCount)) (then (local.set $n (local.get $itemCount))))
    (if (local.get $mode)
      (then (memory.fill (local.get $flags) (i32.eq (local.get $mode) (i32.const 2)) (local.get $n))))
    (if (i32.eqz (local.get $n)) (then (return (i32.const 0))))
    ;; the stack: (node, planes left) pairs at 128
    (i32.store offset=128 (i32.const 0) (i32.const 0))
    (i32.store offset=132 (i32.const 0) (i32.const 63))
    (local.set $sp (i32.const 1))
    (block $done
      (loop $next
        (br_if $done (i32.eqz (local.get $sp)))
        (local.set $sp (i32.sub (local.get $sp) (i32.const 1)))
        (local.set $word (i32.load offset=128 (i32.shl (local.get $sp) (i32.const 3))))
        (local.set $mask (i32.load offset=132 (i32.shl (local.get $sp) (i32.const 3))))
        (local.set $visits (i32.add (local.get $visits) (i32.const 1)))
        (br_if $done (i32.gt_u (local.get $visits) (local.get $nodeCount)))
        (local.set $node (i32.add (local.get $nodes) (i32.mul (local.get $word) (i32.const 112))))
        (local.set $mx (f32x4.max (f32x4.abs (v128.load offset=0 (local.get $node))) (f32x4.abs (v128.load offset=48 (local.get $node)))))
        (local.set $my (f32x4.max (f32x4.abs (v128.load offset=16 (local.get $node))) (f32x4.abs (v128.load offset=64 (local.get $node)))))
        (local.set $mz (f32x4.max (f32x4.abs (v128.load offset=32 (local.get $node))) (f32x4.abs (v128.load offset=80 (local.get $node)))))
        ;; one margin for all planes, from the scales of the leaves' widened test
        (local.set $margin
          (f32x4.add
            (f32x4.mul (f32x4.splat (f32.const 0x1p-18))
              (f32x4.add
                (f32x4.mul (f32x4.splat (f32.demote_f64 (local.get $scaleN)))
                  (f32x4.add (f32x4.add (local.get $mx) (local.get $my)) (local.get $mz)))
                (f32x4.splat (f32.demote_f64 (local.get $scaleD)))))
            (f32x4.splat (f32.const 0x1p-120))))
        (local.set $culled (v128.const i32x4 0 0 0 0))
        (local.set $left (i32x4.splat (local.get $mask)))
        (local.set $j (i32.const 0))
        (loop $plane
          (local.set $bit (i32.shl (i32.const 1) (local.get $j)))
          (if (i32.and (local.get $mask) (local.get $bit))
            (then
              (local.set $pa (i32.add (i32.const 4224) (i32.shl (local.get $j) (i32.const 5))))
              (local.set $a (f32.demote_f64 (f64.load offset=0 (local.get $pa))))
              (local.set $b (f32.demote_f64 (f64.load offset=8 (local.get $pa))))
              (local.set $c (f32.demote_f64 (f64.load offset=16 (local.get $pa))))
              (local.set $d (f32.demote_f64 (f64.load offset=24 (local.get $pa))))
              ;; the positive vertex (the corner farthest along the normal) and the negative one
              (if (f32.ge (local.get $a) (f32.const 0))
                (then (local.set $pvx (v128.load offset=48 (local.get $node))) (local.set $nvx (v128.load offset=0 (local.get $node))))
                (else (local.set $pvx (v128.load offset=0 (local.get $node))) (local.set $nvx (v128.load offset=48 (local.get $node)))))
              (if (f32.ge (local.get $b) (f32.const 0))
                (then (local.set $pvy (v128.load offset=64 (local.get $node))) (local.set $nvy (v128.load offset=16 (local.get $node))))
                (else (local.set $pvy (v128.load offset=16 (local.get $node))) (local.set $nvy (v128.load offset=64 (local.get $node)))))
              (if (f32.ge (local.get $c) (f32.const 0))
                (then (local.set $pvz (v128.load offset=80 (local.get $node))) (local.set $nvz (v128.load offset=32 (local.get $node))))
                (else (local.set $pvz (v128.load offset=32 (local.get $node))) (local.set $nvz (v128.load offset=80 (local.get $node)))))
              (local.set $outer
                (f32x4.add
                  (f32x4.add
                    (f32x4.add (f32x4.mul (f32x4.splat (local.get $a)) (local.get $pvx)) (f32x4.mul (f32x4.splat (local.get $b)) (local.get $pvy)))
                    (f32x4.mul (f32x4.splat (local.get $c)) (local.get $pvz)))
                  (f32x4.splat (local.get $d))))
              (local.set $inner
                (f32x4.add
                  (f32x4.add
                    (f32x4.add (f32x4.mul (f32x4.splat (local.get $a)) (local.get $nvx)) (f32x4.mul (f32x4.splat (local.get $b)) (local.get $nvy)))
                    (f32x4.mul (f32x4.splat (local.get $c)) (local.get $nvz)))
                  (f32x4.splat (local.get $d))))
              (local.set $culled (v128.or (local.get $culled) (f32x4.lt (local.get $outer) (f32x4.neg (local.get $margin)))))
              ;; a plane the box is wholly inside of is dropped for what is below it
              (local.set $left
                (v128.andnot (local.get $left)
                  (v128.and (f32x4.gt (local.get $inner) (local.get $margin)) (i32x4.splat (local.get $bit)))))))
          (local.set $j (i32.add (local.get $j) (i32.const 1)))
          (br_if $plane (i32.lt_u (local.get $j) (i32.const 6))))
        (v128.store offset=64 (i32.const 0) (local.get $left))
        (local.set $culled (v128.or (local.get $culled)
          (i32x4.eq (v128.load offset=96 (local.get $node)) (v128.const i32x4 0x80000000 0x80000000 0x80000000 0x80000000))))
        (local.set $lane (i32.const 0))
        (loop $lanes
          (local.set $w (i32.load offset=96 (i32.add (local.get $node) (i32.shl (local.get $lane) (i32.const 2)))))
          (local.set $l (i32.load offset=64 (i32.shl (local.get $lane) (i32.const 2))))
          ;; the boxes below the slot (mode 0's count)
          (local.set $size
            (if (result i32) (i32.lt_s (local.get $w) (i32.const 0))
              (then (i32.and (i32.shr_u (local.get $w) (i32.const 27)) (i32.const 15)))
              (else
                (if (result i32) (i32.and (i32.gt_s (local.get $w) (local.get $word)) (i32.lt_s (local.get $w) (local.get $nodeCount)))
                  (then (i32.load (i32.add (local.get $sizes) (i32.shl (local.get $w) (i32.const 2)))))
                  (else (i32.const 0))))))
          (if (i32.and (i32x4.bitmask (local.get $culled)) (i32.shl (i32.const 1) (local.get $lane)))
            (then
              ;; culled with all below: mode 2 writes their 0s (an empty slot has none)
              (if (i32.and (i32.eq (local.get $mode) (i32.const 2)) (i32.ne (local.get $w) (i32.const 0x80000000)))
                (then (local.set $visible (i32.add (local.get $visible) (call $markAll (local.get $w) (local.get $n) (i32.const 0))))))
              (if (i32.ne (local.get $w) (i32.const 0x80000000))
                (then (local.set $rejected (i32.add (local.get $rejected) (local.get $size))))))
            (else
              (if (i32.eqz (local.get $l))
                (then
                  ;; accepted with all below: mode 1 writes their 1s
                  (if (i32.eq (local.get $mode) (i32.const 1))
                    (then (local.set $visible (i32.add (local.get $visible) (call $markAll (local.get $w) (local.get $n) (i32.const 1))))))
                  (local.set $accepted (i32.add (local.get $accepted) (local.get $size))))
                (else
                  (if (i32.lt_s (local.get $w) (i32.const 0))
                    (then
                      ;; each box as batch.cullBoxes tests it, over the planes left (the others keep it)
                      (local.set $k (i32.and (local.get $w) (i32.const 0x7ffffff)))
                      (local.set $end (i32.add (local.get $k) (i32.and (i32.shr_u (local.get $w) (i32.const 27)) (i32.const 15))))
                      (if (i32.gt_u (local.get $end) (local.get $itemCount)) (then (local.set $end (local.get $itemCount))))
                      (if (i32.eqz (local.get $mode)) (then (local.set $end (local.get $k))))
                      (block $leafDone
                        (loop $item
                          (br_if $leafDone (i32.ge_u (local.get $k) (local.get $end)))
                          (local.set $bx (i32.load (i32.add (local.get $items) (i32.shl (local.get $k) (i32.const 2)))))
                          (local.set $k (i32.add (local.get $k) (i32.const 1)))
                          (br_if $item (i32.ge_u (local.get $bx) (local.get $n)))
                          (local.set $q (i32.add (local.get $boxes) (i32.mul (local.get $bx) (i32.const 24))))
                          (local.set $x (f64.promote_f32 (f32.load offset=0 (local.get $q))))
                          (local.set $y (f64.promote_f32 (f32.load offset=4 (local.get $q))))
                          (local.set $z (f64.promote_f32 (f32.load offset=8 (local.get $q))))
                          (local.set $ex (f64.promote_f32 (f32.load offset=12 (local.get $q))))
                          (local.set $ey (f64.promote_f32 (f32.load offset=16 (local.get $q))))
                          (local.set $ez (f64.promote_f32 (f32.load offset=20 (local.get $q))))
                          (local.set $out (i32.const 1))
                          (local.set $wb (f64.const 0))
                          (local.set $widened (i32.const 0))
                          (local.set $p (i32.const 0))
                          (block $tested
                            (loop $planes
                              (if (i32.and (local.get $l) (i32.shl (i32.const 1) (local.get $p)))
                                (then
                                  (local.set $pa (i32.add (i32.const 4224) (i32.shl (local.get $p) (i32.const 5))))
                                  (local.set $pa64 (f64.load offset=0 (local.get $pa)))
                                  (local.set $pb64 (f64.load offset=8 (local.get $pa)))
                                  (local.set $pc64 (f64.load offset=16 (local.get $pa)))
                                  ;; src/box-tests.ts, boxVisible: a·x + b·y + c·z + d + (|a|·ex + |b|·ey + |c|·ez)
                                  (local.set $dist
                                    (f64.add
                                      (f64.add
                                        (f64.add
                                          (f64.add (f64.mul (local.get $pa64) (local.get $x)) (f64.mul (local.get $pb64) (local.get $y)))
                                          (f64.mul (local.get $pc64) (local.get $z)))
                                        (f64.load offset=24 (local.get $pa)))
                                      (f64.add
                                        (f64.add (f64.mul (f64.abs (local.get $pa64)) (local.get $ex))
                                          (f64.mul (f64.abs (local.get $pb64)) (local.get $ey)))
                                        (f64.mul (f64.abs (local.get $pc64)) (local.get $ez)))))
                                  ;; below 0: the widened bound, once, −cullSlack(N · M + D), M the box's six |coordinates|
                                  (if (f64.lt (local.get $dist) (local.get $wb))
                                    (then
                                      (if (i32.eqz (local.get $widened))
                                        (then
                                          (local.set $widened (i32.const 1))
                                          (local.set $wb
                                            (f64.neg
                                              (f64.add
                                                (f64.mul
                                                  (f64.mul
                                                    (f64.add
                                                      (f64.mul (local.get $scaleN)
                                                        (f64.add
                                                          (f64.add
                                                            (f64.add
                                                              (f64.add
                                                                (f64.add (f64.abs (local.get $x)) (f64.abs (local.get $y)))
                                                                (f64.abs (local.get $z)))
                                                              (f64.abs (local.get $ex)))
                                                            (f64.abs (local.get $ey)))
                                                          (f64.abs (local.get $ez))))
                                                      (local.get $scaleD))
                                                    (f64.const 4))
                                                  (f64.const 0x1p-50))
                                                (f64.const 0x1p-1000))))))
                                      (if (f64.lt (local.get $dist) (local.get $wb))
                                        (then (local.set $out (i32.const 0)) (br $tested)))))))
                              (local.set $p (i32.add (local.get $p) (i32.const 1)))
                              (br_if $planes (i32.lt_u (local.get $p) (i32.const 6)))))
                          (i32.store8 (i32.add (local.get $flags) (local.get $bx)) (local.get $out))
                          ;; mode 1 counts the 1s, mode 2 the 0s
                          (local.set $visible (i32.add (local.get $visible)
                            (select (local.get $out) (i32.eqz (local.get $out)) (i32.eq (local.get $mode) (i32.const 1)))))
                          (br $item))))
                    (else
                      (if (i32.and (i32.and (i32.gt_s (local.get $w) (local.get $word)) (i32.lt_s (local.get $w) (local.get $nodeCount)))
                            (i32.lt_u (local.get $sp) (i32.const 256)))
                        (then
                          (i32.store offset=128 (i32.shl (local.get $sp) (i32.const 3)) (local.get $w))
                          (i32.store offset=132 (i32.shl (local.get $sp) (i32.const 3)) (local.get $l))
                          (local.set $sp (i32.add (local.get $sp) (i32.const 1)))))))))))
          (local.set $lane (i32.add (local.get $lane) (i32.const 1)))
          (br_if $lanes (i32.lt_u (local.get $lane) (i32.const 4))))
        (br $next)))
    (i32.store offset=96 (i32.const 0) (local.get $accepted))
    (i32.store offset=100 (i32.const 0) (local.get $rejected))
    (local.get $visible))
