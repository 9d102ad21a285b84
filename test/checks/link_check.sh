#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Link check: no object in the core archive may reference an allocation or exception symbol.
#   link_check.sh NM ARCHIVE
set -u
nm_tool=$1; archive=$2
[[ -f $archive ]] || { echo "link-check: $archive not found" >&2; exit 2; }
banned='^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|_Znw[jm].*|_Zna[jm].*|_Zdl.*|_Zda.*|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__dynamic_cast|_ZTI.*)$'
hits=$("$nm_tool" -A -u "$archive" 2>/dev/null | awk '{print $1, $NF}' | while read -r where sym; do
  [[ $sym =~ $banned ]] && echo "$where $sym"
done)
if [[ -n $hits ]]; then
  echo "link-check: $archive references banned symbols:"
  echo "$hits" | sed 's/^/  /'
  exit 1
fi
echo "link-check: $archive clean"
