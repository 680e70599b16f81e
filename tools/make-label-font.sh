#!/bin/sh
# Rasterises the ASCII glyphs 32..126 of DejaVu Sans Mono into resources/fonts/label-font.pgm: a 16 x 6 grid
# of 10 x 20 anti-aliased cells (white on black, row 0 = glyph 32..47). The material view draws its pane
# labels from it (render/LabelText.cpp), so render needs no font engine. Run from the repository root
# after changing the size; needs ImageMagick and fonts-dejavu-core.
set -eu
font=/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf
out=resources/fonts/label-font.pgm
cell_w=10 cell_h=20 size=15
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
code=32
while [ $code -le 126 ]; do
  ch=$(printf "\\$(printf '%03o' $code)")
  # A leading backslash or @ means something to ImageMagick's label: protect them.
  case "$ch" in '\' ) text='\\' ;; '@' ) text='\@' ;; '%' ) text='%%' ;; * ) text="$ch" ;; esac
  if [ $code -eq 32 ]; then
    convert -size ${cell_w}x${cell_h} xc:black "$tmp/032.pgm"
    code=$((code + 1))
    continue
  fi
  convert -background black -fill white -font "$font" -pointsize $size -size ${cell_w}x${cell_h} \
    -gravity center "label:$text" -extent ${cell_w}x${cell_h} "$tmp/$(printf '%03d' $code).pgm"
  code=$((code + 1))
done
montage "$tmp"/*.pgm -tile 16x6 -geometry ${cell_w}x${cell_h}+0+0 -background black -depth 8 "$tmp/atlas.png"
convert "$tmp/atlas.png" -colorspace Gray -depth 8 -compress none "$tmp/atlas.pgm"
convert "$tmp/atlas.pgm" -depth 8 "pgm:$out"
echo "$out: $(identify -format '%wx%h' "$out")"
